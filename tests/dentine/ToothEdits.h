#pragma once
// Edits made in the tests and benchmarks, as a technician would make them.

#include "opal/scene/Tooth.h"

namespace opal::checks {

// A brush stroke over the 5% of the tooth's vertices nearest to one on the side of the crown (the
// outermost along the frame's x at three quarters of the height, so that the tooth's ends stay
// where they are), `depth` mm deep. The edited tooth keeps the axis and thickness it had.
Tooth stroked(const Tooth& tooth, double depth);

}  // namespace opal::checks
