// The experiment's trial loops for srl::q4_12 (see run_learners.hpp).
#include <srl/fixed.hpp>

#include "run_learners.hpp"

namespace srl::host::detail {

bool run_q4_12(const Dataset& data, std::uint64_t seed, TaskResult& out, std::string* error) {
    return run_scalar<srl::q4_12>(data, seed, out, error);
}

}  // namespace srl::host::detail
