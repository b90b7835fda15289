#include "glint/mesh/parallel.hpp"

#include <omp.h>

namespace glint {

OneThreadScope::OneThreadScope(bool active) {
  if (!active) return;
  previous_ = omp_get_max_threads();
  omp_set_num_threads(1);
}

OneThreadScope::~OneThreadScope() {
  if (previous_ > 0) omp_set_num_threads(previous_);
}

}  // namespace glint
