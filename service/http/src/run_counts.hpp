#pragma once
// How many runs are in one state: the queue length for admission and for the health answer.

#include <cstdint>

#include "graincal/store/store.hpp"

namespace graincal::service {

inline std::int64_t countRuns(db::Store& store, db::JobStatus status) {
    db::RunFilter filter;
    filter.status = status;
    filter.paging.limit = 0;
    return store.listRuns(filter).total;
}

}  // namespace graincal::service
