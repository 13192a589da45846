#pragma once
// Edits made in the tests and benchmarks, as a technician would make them.

#include "opal/scene/Tooth.h"

#include <vector>

namespace opal::checks {

// A brush stroke over the 5% of the tooth's vertices nearest to one on the side of the crown (the
// outermost along the frame's x at three quarters of the height, so that the tooth's ends stay
// where they are), `depth` mm deep. The edited tooth keeps the axis and thickness it had.
Tooth stroked(const Tooth& tooth, double depth);

// The teeth with their enamel `nanometres` thicker at the crown: an edit too small to see, which
// the robust builder's memory of the teeth it built lately (RecentDentines.h) does not know, so
// that a benchmark times a full build each time.
std::vector<Tooth> thickened(std::vector<Tooth> teeth, double nanometres);

}  // namespace opal::checks
