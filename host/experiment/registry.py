# SPDX-License-Identifier: MIT
"""The registry for Python: the lists that C++ includes as X-macro files, read from those files.

  learners.def   SRL_LEARNER(alias, "slug", "display name")    include/srl/
  extra_learners.def  SRL_VARIANT(n, w, s, g), SRL_HYBRID(alias, "slug", "display name")
                                                               host/experiment/include/srl/host/
  datasets.def   SRL_ARM(id, "display name"), SRL_SHAPE(inputs, hidden, outputs)
                                                               host/data/include/srl/host/
  scalars.def    SRL_SCALAR(name, C++ type)                    host/experiment/include/srl/host/

The files are looked for next to this module first (an installed report, <prefix>/share/srl),
then at their places in the source tree. Standard library only.
"""

import os
import re
from collections import namedtuple

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PLACES = {
    "learners.def": os.path.join(ROOT, "include", "srl"),
    "datasets.def": os.path.join(ROOT, "host", "data", "include", "srl", "host"),
    "scalars.def": os.path.join(ROOT, "host", "experiment", "include", "srl", "host"),
    "extra_learners.def": os.path.join(ROOT, "host", "experiment", "include", "srl", "host"),
}

Learner = namedtuple("Learner", "alias slug name")
Arm = namedtuple("Arm", "id name")
Scalar = namedtuple("Scalar", "name type")


class Shape(namedtuple("Shape", "inputs hidden outputs")):
    __slots__ = ()

    @property
    def data(self):
        """The data set's shape, e.g. "6x3"."""
        return f"{self.inputs}x{self.outputs}"

    @property
    def network(self):
        """The network's shape, e.g. "6x7x3"."""
        return f"{self.inputs}x{self.hidden}x{self.outputs}"


FORMS = {
    "SRL_LEARNER": (r'([A-Za-z_]\w*), "([a-z0-9-]+)", "([^"]+)"', Learner, (str, str, str)),
    "SRL_ARM": (r'([a-z_][a-z0-9_]*), "([^"]+)"', Arm, (str, str)),
    "SRL_SHAPE": (r"([1-9][0-9]*), ([1-9][0-9]*), ([1-9][0-9]*)", Shape, (int, int, int)),
    "SRL_SCALAR": (r"([A-Za-z_]\w*), ([A-Za-z_:][\w:]*)", Scalar, (str, str)),
    # a rule variant v-<n>-<w><s><g>: its slug is also its display name, it has no alias
    "SRL_VARIANT": (r"([sun]), ([y1]), ([aq]), ([y1])", lambda n, w, s, g: Learner("", f"v-{n}-{w}{s}{g}",
                                                                                     f"v-{n}-{w}{s}{g}"),
                    (str, str, str, str)),
    "SRL_HYBRID": (r'([A-Za-z_]\w*), "([a-z0-9-]+)", "([^"]+)"', Learner, (str, str, str)),
}


def path(name):
    """Where the registry file `name` is: beside this module, else in the source tree."""
    beside = os.path.join(HERE, name)
    return beside if os.path.exists(beside) else os.path.join(PLACES[name], name)


def entries(name, *macros):
    """The entries of the `macros` in registry file `name`, in file order, as named tuples."""
    where = path(name)
    out = []
    with open(where, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            line = line.rstrip("\n")
            macro = next((m for m in macros if line.startswith(m + "(")), None)
            if macro is None:
                continue
            form, kind, types = FORMS[macro]
            m = re.fullmatch(re.escape(macro) + r"\(" + form + r"\)", line)
            if not m:
                raise ValueError(f"{where} line {number}: {line!r} is not {macro}(...) in the file's documented form")
            out.append(kind(*(t(v) for t, v in zip(types, m.groups()))))
    if not out:
        raise ValueError(f"{where}: no {' or '.join(macros)}(...) entries")
    return tuple(out)


def learners():
    """The paper's six: the default set of `srl replicate`."""
    return entries("learners.def", "SRL_LEARNER")


def extra_learners():
    """The rule variants and the hybrid schedules (extra_learners.def), in its order."""
    return entries("extra_learners.def", "SRL_VARIANT", "SRL_HYBRID")


def all_learners():
    """Every learner `srl replicate --learners` knows, in the outputs' order: the paper's six, then the others."""
    return learners() + extra_learners()


def arms():
    return entries("datasets.def", "SRL_ARM")


def shapes():
    return entries("datasets.def", "SRL_SHAPE")


def scalars():
    return entries("scalars.def", "SRL_SCALAR")
