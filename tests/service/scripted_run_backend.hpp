#pragma once
// A small deterministic laboratory for the server's tests, its test executable and its
// benchmark: the real lab takes minutes and its spec is still changing, while the server's
// behaviour (queueing, caching, progress, cancellation, failures) needs runs whose length and
// outcome the test chooses.
//
// Its spec: {"test": "packing" | "oedometer" | "biaxial" | "triaxial",   (required)
//            "steps": 1-10000 (default 5), "step_ms": 0-60000 (default 1),
//            "outcome": "ok" | "fail" | "throw" (default "ok"), "label": text (default ""),
//            "packing_key": text (default ""; when set, the run asks the packing hooks for it
//            and stores a one-grain packing under it when there is none),
//            "hold_until_file": a path (absent by default; when given, the run waits before its
//            last step until that file exists, polling cancellation meanwhile)}.
// A run sleeps step_ms per step, reports progress after each step and polls cancellation before
// each; unknown fields and wrong types are refused with the field's JSON pointer, as the real
// lab does. The hold lets a test pin a run in the running state until it says otherwise, in this
// process or another, so what it checks does not depend on how fast a loaded machine runs.

#include <atomic>
#include <memory>

#include "graincal/jobs/run_backend.hpp"

namespace graincal::service::testing {

inline constexpr const char* kTestEngineVersion = "test-lab-1";
inline constexpr const char* kTestInterpretationVersion = "test-interpretation-1";

/// How many times the lab's runner was called (shared by copies of the laboratory).
struct LabCalls {
    std::atomic<int> runs{0};
};

RunBackend scriptedRunBackend(std::shared_ptr<LabCalls> calls = std::make_shared<LabCalls>());

}  // namespace graincal::service::testing
