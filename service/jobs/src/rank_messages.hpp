#pragma once
// What rank 0 and the other ranks say to each other. Every message is a JSON object (its tag
// says which kind); a run's messages carry the ticket rank 0 gave it when it handed it out, so a
// late word about a run that was handed out again elsewhere is recognised and dropped.
//
//   rank r -> 0   hello        {"slots"}                       r runs this many runs at a time
//   rank r -> 0   heartbeat    {}                              every second: r is alive
//   0 -> rank r   run          {"ticket", "spec"}              run this canonical spec
//   0 -> rank r   cancel       {"ticket"}                      its cancellation hook says yes
//   rank r -> 0   progress     {"ticket", "phase", "percent"}
//   rank r -> 0   load_packing {"ticket", "key"}               the store's packing, please
//   0 -> rank r   packing      {"ticket", "text"}              ... "" when there is none
//   rank r -> 0   store_packing {"ticket", "packing"}          keep this packing
//   rank r -> 0   result       {"ticket", "result"} or {"ticket", "thrown", "what"?}
//   0 -> rank r   stop         {}                              no more runs: exit
//
// The result travels as the laboratory returned it, so rank 0 stores exactly what a run on its
// own threads would have stored: the JSON text of a number is its shortest exact form, which
// parses back to the same double.

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

#include "graincal/lab/runner.hpp"

namespace graincal::service::ranks {

using Clock = std::chrono::steady_clock;

// How long a rank's message loop, rank 0's or another's, sleeps after a pass that neither sent
// nor received anything: both ends poll MPI alike.
constexpr auto kIdleSleep = std::chrono::microseconds(500);

enum Tag : int {
    hello = 1,
    heartbeat,
    run,
    cancel,
    progress,
    loadPacking,
    packing,
    storePacking,
    result,
    stop,
};

inline std::string encode(const nlohmann::json& message) {
    return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

inline nlohmann::json decode(const std::string& bytes) {
    return nlohmann::json::parse(bytes, nullptr, false);
}

inline nlohmann::json packingJson(const lab::StoredPacking& packing) {
    return {{"key", packing.key},           {"spec", packing.specJson},
            {"text", packing.text},         {"particles", packing.particles},
            {"porosity", packing.porosity}, {"coordination_number", packing.coordinationNumber}};
}

inline lab::StoredPacking packingFromJson(const nlohmann::json& json) {
    return {.key = json.at("key").get<std::string>(),
            .specJson = json.at("spec").get<std::string>(),
            .text = json.at("text").get<std::string>(),
            .particles = json.at("particles").get<std::size_t>(),
            .porosity = json.at("porosity").get<double>(),
            .coordinationNumber = json.at("coordination_number").get<double>()};
}

}  // namespace graincal::service::ranks
