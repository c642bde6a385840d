# SPDX-License-Identifier: MIT
# What the cross-compiler checks share (check_arm.cmake, check_riscv.cmake): compiling one
# translation unit, finding the symbols of an object that match a list of patterns, and
# failing on them.
# Included by those scripts (cmake -P), not by the build.

# The symbols that betray floating point: libgcc's soft-float helpers (also the names of
# the RISC-V ones), the Arm EABI's, libm's functions, and the core's double tables.
set(SRL_FLOAT_SYMBOL_PATTERNS
  "^__aeabi_[fd][a-z0-9]+$"                          # EABI single/double helpers: fadd, dmul, fcmplt, d2iz, f2d ...
  "^__aeabi_u?[il]2[fd]$"                            # integer to float/double: i2f, ui2d, l2f, ul2d
  "^__(add|sub|mul|div|neg)[sdt]f[23]$"              # libgcc's soft-float arithmetic
  "^__(eq|ne|lt|le|gt|ge|un|unord|cmp)[sdt]f2$"      # libgcc's soft-float comparisons
  "^__powi[sdt]f2$"                                  # libgcc's integer power
  "^__float(un)?[sdt]i[sdt]f$"                        # libgcc's int -> float
  "^__fix(uns)?[sdt]f[sdt]i$"                         # libgcc's float -> int
  "^__(extend|trunc)[sdt]f[sdt]f2$"                   # libgcc's float <-> double
  "^(exp|exp2|expm1|log|log2|log10|log1p|pow|sqrt|cbrt|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|floor|ceil|round|lround|llround|trunc|fabs|fmod|remainder|ldexp|frexp|modf|scalbn|hypot|erf|erfc|lgamma|tgamma|nearbyint|rint|lrint|fmin|fmax|fma|copysign)[fl]?$"
  "^_ZN3srl8ziggurat(6tables|12float_tables)"        # the core's double tables in the image
)

# srl_cross_compile(<tag> <compiler> <src> <obj> <flag>...): compiles SRC into OBJ; fails
# the test with the compiler's output.
function(srl_cross_compile tag compiler src obj)
  execute_process(COMMAND "${compiler}" ${ARGN} -c "${src}" -o "${obj}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    string(REPLACE ";" " " _flags "${ARGN}")
    message(FATAL_ERROR "${tag}: compiling ${src} failed (${compiler} ${_flags}):\n${_out}")
  endif()
  # Nothing of the core may reach a user's build log: no note either (-Wpsabi's are notes).
  if(_out MATCHES "note:")
    message(FATAL_ERROR "${tag}: compiling ${src} printed notes:\n${_out}")
  endif()
endfunction()

# srl_cross_symbols(<tag> <nm> <obj> <out_var> <pattern>...): sets OUT_VAR to the symbols of
# OBJ (defined or referenced) that match one of the patterns.
function(srl_cross_symbols tag nm obj out_var)
  execute_process(COMMAND "${nm}" "${obj}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _syms ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${tag}: ${nm} ${obj} failed: ${_err}")
  endif()
  string(REPLACE "\n" ";" _lines "${_syms}")
  set(_found "")
  foreach(_line IN LISTS _lines)
    string(REGEX REPLACE "^.* " "" _name "${_line}")  # nm: [value] type name
    if(_name STREQUAL "")
      continue()
    endif()
    foreach(_p IN LISTS ARGN)
      if(_name MATCHES "${_p}")
        list(APPEND _found "${_name}")
        break()
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES _found)
  set(${out_var} "${_found}" PARENT_SCOPE)
endfunction()

# srl_cross_require_caught(<tag> <what> <caught> <symbol>...): fails the test unless every
# SYMBOL is in the list CAUGHT, the detector's findings in the negative control WHAT.
function(srl_cross_require_caught tag what caught)
  foreach(_must IN LISTS ARGN)
    if(NOT _must IN_LIST caught)
      message(FATAL_ERROR "${tag}: FAILED: the detector missed ${_must} in ${what} "
                          "(caught: '${caught}'): the check above cannot be trusted")
    endif()
  endforeach()
endfunction()

# srl_cross_require_none(<tag> <nm> <obj> <what> <pattern>...): fails the test, naming WHAT,
# when OBJ has a symbol that matches one of the patterns.
function(srl_cross_require_none tag nm obj what)
  srl_cross_symbols(${tag} "${nm}" "${obj}" _bad ${ARGN})
  if(_bad)
    string(REPLACE ";" ", " _bad "${_bad}")
    message(FATAL_ERROR "${tag}: FAILED: ${what}: ${_bad}")
  endif()
endfunction()
