// FNV-1a, 64-bit (Fowler, Noll, Vo; IETF draft-eastlake-fnv): for each byte b,
// h = (h XOR b) * 1099511628211, starting from h = 14695981039346656037. Fast, stable across
// platforms and builds (unlike std::hash), and good enough to narrow a lookup that is then
// decided on the full text.

#include <cstdint>

#include "graincal/store/store.hpp"

namespace graincal::db {

std::string hashSpec(std::string_view canonicalSpec) {
    std::uint64_t hash = 14695981039346656037ULL;
    for (const char character : canonicalSpec) {
        hash ^= static_cast<unsigned char>(character);
        hash *= 1099511628211ULL;
    }
    constexpr char kDigits[] = "0123456789abcdef";
    std::string hex(16, '0');
    for (int digit = 15; digit >= 0; --digit) {
        hex[static_cast<std::size_t>(digit)] = kDigits[hash & 0xF];
        hash >>= 4;
    }
    return hex;
}

}  // namespace graincal::db
