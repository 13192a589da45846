#include "opal/scene/EffectSettings.h"

#include "opal/util/NumberList.h"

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
    auto parsed = parseNumberList(parameter.name, text);
    if (!parsed) return makeError(parsed.error());
    std::vector<double> numbers = std::move(parsed).value();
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
