#include "graincal/contract/fields.hpp"

#include <cmath>
#include <sstream>

namespace graincal::contract::detail {

namespace {
std::string show(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::ostringstream out;
    out << v;
    return out.str();
}

std::string typeName(const nlohmann::json& v) {
    return v.type_name();
}
}  // namespace

std::string showNumber(double value) {
    return show(value);
}

SpecError outOfRange(const std::string& pointer, double value, const Range& range,
                     const std::string& unit) {
    return SpecError(pointer,
                     "is " + show(value) + ", outside the allowed range " + range.describe(unit));
}

std::string Range::describe(const std::string& unit) const {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, bug 105329) on "literal" + string.
    std::string text(lowOpen ? "(" : "[");
    text.append(show(low)).append(", ").append(show(high)).append(highOpen ? ")" : "]");
    if (!unit.empty()) text.append(" ").append(unit);
    return text;
}

bool Range::contains(double v) const {
    if (std::isnan(v)) return false;
    if (lowOpen ? !(v > low) : !(v >= low)) return false;
    if (highOpen ? !(v < high) : !(v <= high)) return false;
    return true;
}

Fields::Fields(const nlohmann::json* object, std::string pointer)
    : object_(object), pointer_(std::move(pointer)) {
    if (object_ && !object_->is_null() && !object_->is_object())
        throw SpecError(pointer_.empty() ? "/" : pointer_,
                        "must be an object, not " + typeName(*object_));
    if (object_ && object_->is_null()) object_ = nullptr;
}

const nlohmann::json* Fields::find(const std::string& key) {
    read_.insert(key);
    if (!object_) return nullptr;
    const auto it = object_->find(key);
    if (it == object_->end() || it->is_null()) return nullptr;
    return &*it;
}

bool Fields::has(const std::string& key) const {
    return object_ && object_->contains(key) && !(*object_)[key].is_null();
}

double Fields::number(const std::string& key, double fallback, const Range& range,
                      const std::string& unit) {
    const auto value = optionalNumber(key, range, unit);
    const double v = value ? *value : fallback;
    canonical_[key] = v;
    return v;
}

std::optional<double> Fields::nullableNumber(const std::string& key, double fallback,
                                             const Range& range, const std::string& unit) {
    if (object_ && object_->contains(key) && (*object_)[key].is_null()) {
        read_.insert(key);
        canonical_[key] = nullptr;
        return std::nullopt;
    }
    return number(key, fallback, range, unit);
}

std::optional<double> Fields::optionalNumber(const std::string& key, const Range& range,
                                             const std::string& unit) {
    const auto* v = find(key);
    if (!v) {
        canonical_[key] = nullptr;
        return std::nullopt;
    }
    if (!v->is_number())
        throw SpecError(pointerTo(key),
                        "must be a number in " + range.describe(unit) + ", not " + typeName(*v));
    const double x = v->get<double>();
    if (!range.contains(x))
        throw SpecError(pointerTo(key),
                        "is " + show(x) + ", outside the allowed range " + range.describe(unit));
    canonical_[key] = x;
    return x;
}

std::int64_t Fields::integer(const std::string& key, std::int64_t fallback, std::int64_t low,
                             std::int64_t high) {
    const auto* v = find(key);
    std::int64_t x = fallback;
    if (v) {
        const bool whole =
            v->is_number_integer() ||
            (v->is_number_float() && std::floor(v->get<double>()) == v->get<double>());
        if (!whole)
            throw SpecError(pointerTo(key),
                            "must be a whole number in [" + std::to_string(low) + ", " +
                                std::to_string(high) + "], not " +
                                (v->is_number() ? show(v->get<double>()) : typeName(*v)));
        const double d = v->get<double>();
        if (d < double(low) || d > double(high))
            throw SpecError(pointerTo(key), "is " + show(d) + ", outside the allowed range [" +
                                                std::to_string(low) + ", " + std::to_string(high) +
                                                "]");
        x = std::int64_t(d);
    }
    canonical_[key] = x;
    return x;
}

bool Fields::boolean(const std::string& key, bool fallback) {
    const auto* v = find(key);
    bool x = fallback;
    if (v) {
        if (!v->is_boolean())
            throw SpecError(pointerTo(key), "must be true or false, not " + typeName(*v));
        x = v->get<bool>();
    }
    canonical_[key] = x;
    return x;
}

std::string Fields::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) {
    const auto* v = find(key);
    std::string x = fallback;
    std::string list;
    for (const auto& a : allowed)
        list += (list.empty() ? "\"" : ", \"") + a + "\"";
    if (v) {
        if (!v->is_string()) throw SpecError(pointerTo(key), "must be one of " + list);
        x = v->get<std::string>();
        bool known = false;
        for (const auto& a : allowed)
            known = known || x == a;
        if (!known) throw SpecError(pointerTo(key), "is \"" + x + "\"; allowed: " + list);
    }
    canonical_[key] = x;
    return x;
}

std::optional<std::string> Fields::optionalText(const std::string& key) {
    const auto* v = find(key);
    if (!v) {
        canonical_[key] = nullptr;
        return std::nullopt;
    }
    if (!v->is_string() || v->get<std::string>().empty())
        throw SpecError(pointerTo(key), "must be a non-empty string");
    canonical_[key] = v->get<std::string>();
    return v->get<std::string>();
}

std::vector<double> Fields::numbers(const std::string& key, const std::vector<double>& fallback,
                                    const Range& range, const std::string& unit, bool allowEmpty) {
    const auto* v = find(key);
    std::vector<double> xs = fallback;
    if (v) {
        xs.clear();
        if (v->is_number()) {
            xs.push_back(v->get<double>());
        } else if (v->is_array()) {
            for (const auto& item : *v) {
                if (!item.is_number())
                    throw SpecError(pointerTo(key), "must be a list of numbers in " +
                                                        range.describe(unit) + ", found " +
                                                        typeName(item));
                xs.push_back(item.get<double>());
            }
        } else {
            throw SpecError(pointerTo(key), "must be a list of numbers, not " + typeName(*v));
        }
        if (xs.size() > 10000) throw SpecError(pointerTo(key), "holds more than 10000 values");
    }
    if (xs.empty() && !allowEmpty) throw SpecError(pointerTo(key), "must not be empty");
    for (std::size_t k = 0; k < xs.size(); ++k)
        if (!range.contains(xs[k]))
            throw SpecError(
                pointerTo(key) + "/" + std::to_string(k),
                "is " + show(xs[k]) + ", outside the allowed range " + range.describe(unit));
    canonical_[key] = xs;
    return xs;
}

const nlohmann::json* Fields::object(const std::string& key) {
    const auto* v = find(key);
    if (v && !v->is_object())
        throw SpecError(pointerTo(key), "must be an object, not " + typeName(*v));
    return v;
}

nlohmann::json Fields::finish() {
    if (object_) {
        for (auto it = object_->begin(); it != object_->end(); ++it) {
            if (read_.count(it.key())) continue;
            std::string known;
            for (const auto& k : read_)
                known += (known.empty() ? "" : ", ") + k;
            throw SpecError(pointerTo(it.key()), "is not a known field here; known: " + known);
        }
    }
    return canonical_;
}

}  // namespace graincal::contract::detail
