// The experiment's trial loops for srl::q16_16 (see run_learners.hpp).
#include <srl/fixed.hpp>

#include "run_learners.hpp"

namespace srl::host::detail {

bool run_q16_16(const Dataset& data, std::uint64_t seed, TaskResult& out, std::string* error) {
    return run_scalar<srl::q16_16>(data, seed, out, error);
}

}  // namespace srl::host::detail
