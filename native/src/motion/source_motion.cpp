#include "sinc/source_motion.h"

namespace sinc {

int SourceSkeleton::index(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sinc
