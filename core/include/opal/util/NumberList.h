#pragma once
// A ','-separated list of numbers as users type them on the command line and in settings
// ("0.60,1.05,1.86", spaces around each allowed): every piece a finite number, or an error that
// names the setting and the piece.

#include "opal/util/Result.h"

#include <string_view>
#include <vector>

namespace opal {

Result<std::vector<double>> parseNumberList(std::string_view name, std::string_view text);

}  // namespace opal
