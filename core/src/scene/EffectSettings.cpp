#include "opal/scene/EffectSettings.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace opal {

std::vector<double> EffectSettings::value(const EffectParameter& parameter) const {
    const auto it = values_.find(parameter.name);
    return it == values_.end() ? parameter.default_value : it->second;
}

namespace {
std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}
}  // namespace

Status EffectSettings::set(const EffectParameter& parameter, std::string_view text) {
    std::vector<double> numbers;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string_view piece = text.substr(start, end - start);
        double value = 0.0;
        const auto [rest, error] = std::from_chars(piece.data(), piece.data() + piece.size(), value);
        if (error != std::errc() || rest != piece.data() + piece.size() || !std::isfinite(value))
            return makeError(parameter.name + ": \"" + std::string(piece) + "\" is not a number");
        numbers.push_back(value);
        start = end + 1;
    }
    const std::size_t wanted = parameter.default_value.size();
    if (numbers.size() == 1 && wanted > 1) numbers.assign(wanted, numbers.front());
    if (numbers.size() != wanted)
        return makeError(parameter.name + " takes " + std::to_string(wanted) + " value" + (wanted == 1 ? "" : "s") +
                         ", not " + std::to_string(numbers.size()));
    for (const double value : numbers)
        if (value < parameter.min || value > parameter.max)
            return makeError(parameter.name + " = " + number(value) + " is outside " + number(parameter.min) + " .. " +
                             number(parameter.max));
    values_[parameter.name] = std::move(numbers);
    return Status::success();
}

const EffectParameter* findParameter(const std::vector<EffectParameter>& parameters, std::string_view name) {
    for (const EffectParameter& parameter : parameters)
        if (parameter.name == name) return &parameter;
    return nullptr;
}

}  // namespace opal
