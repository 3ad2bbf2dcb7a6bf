#pragma once
// The one error every contract raises for input it refuses, before any work is spent on it.

#include <stdexcept>
#include <string>

namespace graincal::contract {

/// A spec that cannot run: names the field (JSON pointer, e.g. "/material/E_MPa") and says what
/// is allowed. Raised before any simulation starts.
class SpecError : public std::invalid_argument {
  public:
    SpecError(std::string field, const std::string& message)
        : std::invalid_argument(field + ": " + message),
          field_(std::move(field)),
          message_(message) {}
    const std::string& field() const { return field_; }
    /// What is wrong, without the field: to say it again from where the object sits in a
    /// larger document.
    const std::string& message() const { return message_; }

  private:
    std::string field_;
    std::string message_;
};

}  // namespace graincal::contract
