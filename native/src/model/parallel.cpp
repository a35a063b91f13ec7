// The checks of ParallelParams (sinc/parallel.h).
#include "sinc/parallel.h"

#include <string>

#include "sinc/error.h"

namespace sinc {

void parallel_params_validate(const ParallelParams& p) {
  auto fail = [](const std::string& what) { throw Error("parallel: " + what); };
  if (p.world_size < 1 || p.world_size > 4096)
    fail("WORLD_SIZE (--world-size) must be in [1, 4096], got " + std::to_string(p.world_size));
  if (p.rank < 0 || p.rank >= p.world_size)
    fail("RANK (--rank) must be in [0, WORLD_SIZE - 1] = [0, " + std::to_string(p.world_size - 1) + "], got " +
         std::to_string(p.rank));
  if (p.local_rank < 0) fail("LOCAL_RANK must be >= 0, got " + std::to_string(p.local_rank));
  if (p.master_port < 1 || p.master_port > 65535)
    fail("MASTER_PORT (--master-port) must be in [1, 65535], got " + std::to_string(p.master_port));
  if (p.world_size > 1 && p.master_addr.empty()) fail("MASTER_ADDR (--master-addr) is empty");
  if (!(p.timeout_s >= 1 && p.timeout_s <= 86400))
    fail("the timeout (SINC_PARALLEL_TIMEOUT, --parallel-timeout) must be in [1, 86400] s, got " +
         std::to_string(p.timeout_s));
}

}  // namespace sinc
