#include "opal/util/NumberList.h"

#include <charconv>
#include <cmath>
#include <string>

namespace opal {

Result<std::vector<double>> parseNumberList(std::string_view name, std::string_view text) {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        std::string_view part = text.substr(start, end - start);
        const auto first = part.find_first_not_of(" \t"), last = part.find_last_not_of(" \t");
        part = first == std::string_view::npos ? std::string_view() : part.substr(first, last - first + 1);
        double value = 0.0;
        const auto [pointer, error] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || error != std::errc() || pointer != part.data() + part.size() || !std::isfinite(value))
            return makeError(std::string(name) + ": \"" + std::string(part) + "\" is not a number");
        values.push_back(value);
        start = end + 1;
    }
    return values;
}

}  // namespace opal
