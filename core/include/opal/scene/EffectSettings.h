#pragma once
// Settings that render-pass plugins offer, by name ("stains.severity"), and the values the user
// gave them. A plugin lists its parameters (RenderPassPlugin::parameters()); the host sets them
// from `opal-render --set NAME=VALUE` (the same option as the material's) and, later, from the
// GUI; the plugin's pass reads them from the scene each frame. A value is one number or three
// (R, G, B); a value outside the parameter's range is refused, since for an effect the range is
// what the model means, not a measured interval.

#include "opal/util/Result.h"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace opal {

struct EffectParameter {
    std::string name;                  // "<plugin's prefix>.<what>", lower case
    std::vector<double> default_value; // one number, or three for a colour
    double min = 0.0;
    double max = 1.0;
    std::string description;           // for --list-plugins and tooltips
};

class EffectSettings {
public:
    // The value the user set, else the parameter's default.
    std::vector<double> value(const EffectParameter& parameter) const;
    double scalar(const EffectParameter& parameter) const { return value(parameter).front(); }

    // Parses "0.8" or "0.6,0.3,0.1" for one of the known parameters. Returns an error naming the
    // parameter when the count or the range is wrong; nothing changes then.
    Status set(const EffectParameter& parameter, std::string_view value);
    bool isSet(const std::string& name) const { return values_.count(name) != 0; }
    // Everything set, by name: for sessions.
    const std::map<std::string, std::vector<double>>& values() const { return values_; }
    // A value kept as it is, for a setting whose plugin is not loaded (a session keeps it).
    void setUnchecked(const std::string& name, std::vector<double> value) { values_[name] = std::move(value); }
    void clear(const std::string& name) { values_.erase(name); }

private:
    std::map<std::string, std::vector<double>> values_;
};

// The parameter of that name, or nullptr.
const EffectParameter* findParameter(const std::vector<EffectParameter>& parameters, std::string_view name);

}  // namespace opal
