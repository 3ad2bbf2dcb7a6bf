#pragma once
// Reads one JSON object of a spec: each field is taken with its default, its type and its range
// checked, and whatever is left over is refused — so a typo is an error that names the field,
// never a silently ignored input.

#include "graincal/contract/spec_error.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace graincal::contract::detail {

/// An interval for a number; `open` ends exclude their bound. Infinite bounds print as inf.
struct Range {
    double low;
    double high;
    bool lowOpen = false;
    bool highOpen = false;
    std::string describe(const std::string& unit) const;
    bool contains(double value) const;
};

/// The intervals the tables declare, by which ends are open.
/// (low, high]: the usual range of a positive physical quantity with a sanity cap.
inline Range above(double low, double high) {
    return {low, high, true, false};
}
/// [low, high)
inline Range fromBelow(double low, double high) {
    return {low, high, false, true};
}
/// (low, high)
inline Range open(double low, double high) {
    return {low, high, true, true};
}
/// [low, high]
inline Range closed(double low, double high) {
    return {low, high, false, false};
}

/// A number as messages show it (shortest form; infinities as inf).
std::string showNumber(double value);

/// "<pointer>: is <value>, outside the allowed range <range> <unit>": for checks that involve
/// several fields, worded as the table's own range checks.
SpecError outOfRange(const std::string& pointer, double value, const Range& range,
                     const std::string& unit = "");

class Fields {
  public:
    /// `object` may be null (then every field takes its default); `pointer` is where it sits.
    Fields(const nlohmann::json* object, std::string pointer);

    double number(const std::string& key, double fallback, const Range& range,
                  const std::string& unit = "");
    /// A number whose default is not null but that may be set to null (absent: the default;
    /// null: null), so that one field can stand aside for another.
    std::optional<double> nullableNumber(const std::string& key, double fallback,
                                         const Range& range, const std::string& unit = "");
    std::optional<double> optionalNumber(const std::string& key, const Range& range,
                                         const std::string& unit = "");
    std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t low,
                         std::int64_t high);
    bool boolean(const std::string& key, bool fallback);
    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed);
    std::optional<std::string> optionalText(const std::string& key);
    /// A list of numbers (a single number is taken as a list of one).
    std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                                const Range& range, const std::string& unit = "",
                                bool allowEmpty = false);
    /// A nested object (null when absent), for its own Fields.
    const nlohmann::json* object(const std::string& key);
    bool has(const std::string& key) const;
    /// Refuses any field that was not read; returns the canonical object.
    nlohmann::json finish();
    nlohmann::json& canonical() { return canonical_; }
    std::string pointerTo(const std::string& key) const { return pointer_ + "/" + key; }

  private:
    const nlohmann::json* find(const std::string& key);
    const nlohmann::json* object_;
    std::string pointer_;
    std::set<std::string> read_;
    nlohmann::json canonical_ = nlohmann::json::object();
};

}  // namespace graincal::contract::detail
