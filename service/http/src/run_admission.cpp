#include "run_admission.hpp"

#include <string>

#include "json_response.hpp"
#include "run_counts.hpp"

namespace graincal::service {

RunAdmission::RunAdmission(db::Store& store, std::int64_t queueLimit)
    : store_(store), queueLimit_(queueLimit) {}

void RunAdmission::refuseWhileFull() {
    const std::int64_t queued = countRuns(store_, db::JobStatus::queued);
    if (queued >= queueLimit_) {
        throw ApiError(429, "the queue is full (" + std::to_string(queued) +
                                " runs waiting, limit " + std::to_string(queueLimit_) +
                                "); submit again when some have run");
    }
}

}  // namespace graincal::service
