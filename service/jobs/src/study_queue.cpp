#include "graincal/jobs/study_queue.hpp"

#include <algorithm>
#include <exception>

#include "graincal/jobs/log.hpp"

namespace graincal::service {

StudyQueue::StudyQueue(int threads, std::size_t waitingLimit)
    : threadCount_(std::max(1, threads)), waitingLimit_(waitingLimit) {}

StudyQueue::~StudyQueue() {
    stop();
}

void StudyQueue::start() {
    for (int index = 0; index < threadCount_; ++index)
        threads_.emplace_back([this] { work(); });
}

bool StudyQueue::acceptsMore() {
    std::lock_guard lock(mutex_);
    return !stopping_ && waiting_.size() < waitingLimit_;
}

void StudyQueue::submit(StudyKind kind, std::int64_t id, Study study) {
    {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
        waiting_.push_back({{kind, id}, std::move(study)});
    }
    queued_.notify_one();
}

StudyQueue::Cancellation StudyQueue::cancel(StudyKind kind, std::int64_t id) {
    const Key key{kind, id};
    std::lock_guard lock(mutex_);
    const auto waiting =
        std::ranges::find_if(waiting_, [&](const Entry& entry) { return entry.key == key; });
    if (waiting != waiting_.end()) {
        waiting_.erase(waiting);
        return Cancellation::removed;
    }
    if (const auto running = running_.find(key); running != running_.end()) {
        running->second->cancelRequested = true;
        return Cancellation::requested;
    }
    return Cancellation::unknown;
}

bool StudyQueue::pause(std::chrono::milliseconds duration) {
    std::unique_lock lock(mutex_);
    return !stoppingBegan_.wait_for(lock, duration, [this] { return stopping_; });
}

void StudyQueue::stop() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        waiting_.clear();
        for (auto& [key, signals] : running_)
            signals->stopping = true;
    }
    queued_.notify_all();
    stoppingBegan_.notify_all();
    for (std::thread& thread : threads_) {
        if (thread.joinable()) thread.join();
    }
}

std::string StudyQueue::describe(const Key& key) {
    const char* kind = key.first == StudyKind::sweep         ? "sweep "
                       : key.first == StudyKind::calibration ? "calibration "
                                                             : "soil report ";
    return kind + std::to_string(key.second);
}

void StudyQueue::work() {
    while (true) {
        Entry entry;
        auto signals = std::make_shared<StudySignals>();
        {
            std::unique_lock lock(mutex_);
            queued_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
            if (stopping_) return;
            entry = std::move(waiting_.front());
            waiting_.pop_front();
            running_[entry.key] = signals;
        }
        try {
            entry.study(*signals);
        } catch (const std::exception& error) {
            logLine(describe(entry.key) + " ended with an error: " + error.what());
        } catch (...) {
            logLine(describe(entry.key) + " ended with something that is not an exception");
        }
        std::lock_guard lock(mutex_);
        running_.erase(entry.key);
    }
}

}  // namespace graincal::service
