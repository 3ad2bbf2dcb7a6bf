#include "curve_encoding.hpp"

#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "graincal/store/store.hpp"

namespace graincal::db {

std::string encodeColumns(const std::vector<std::string>& columns) {
    return nlohmann::json(columns).dump();
}

std::vector<std::string> decodeColumns(std::string_view columnsJson) {
    try {
        return nlohmann::json::parse(columnsJson).get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& error) {
        throw StoreError("decoding curve columns: " + std::string(error.what()));
    }
}

std::string encodeSamples(const std::vector<double>& values) {
    std::string bytes(values.size() * 8, '\0');
    for (std::size_t index = 0; index < values.size(); ++index) {
        const auto bits = std::bit_cast<std::uint64_t>(values[index]);
        for (std::size_t byte = 0; byte < 8; ++byte) {
            bytes[index * 8 + byte] = static_cast<char>((bits >> (8 * byte)) & 0xFF);
        }
    }
    return bytes;
}

std::vector<double> decodeSamples(std::string_view bytes) {
    if (bytes.size() % 8 != 0) {
        throw StoreError("decoding curve samples: " + std::to_string(bytes.size()) +
                         " bytes is not a whole number of doubles");
    }
    std::vector<double> values(bytes.size() / 8);
    for (std::size_t index = 0; index < values.size(); ++index) {
        std::uint64_t bits = 0;
        for (std::size_t byte = 0; byte < 8; ++byte) {
            bits |= std::uint64_t{static_cast<unsigned char>(bytes[index * 8 + byte])}
                    << (8 * byte);
        }
        values[index] = std::bit_cast<double>(bits);
    }
    return values;
}

}  // namespace graincal::db
