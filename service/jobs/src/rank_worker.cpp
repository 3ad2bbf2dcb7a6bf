#include "rank_worker.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "rank_messages.hpp"

namespace graincal::service::ranks {
namespace {

using nlohmann::json;

constexpr auto kHeartbeat = std::chrono::seconds(1);
// Rank 0 writes progress to the store at most every few hundred milliseconds; more would only
// be dropped there.
constexpr auto kProgressInterval = std::chrono::milliseconds(100);

class Outbox {
  public:
    void post(int tag, const json& message) {
        std::lock_guard lock(mutex_);
        messages_.emplace_back(tag, encode(message));
    }
    std::deque<std::pair<int, std::string>> take() {
        std::lock_guard lock(mutex_);
        return std::exchange(messages_, {});
    }
    bool empty() {
        std::lock_guard lock(mutex_);
        return messages_.empty();
    }

  private:
    std::mutex mutex_;
    std::deque<std::pair<int, std::string>> messages_;
};

struct Job {
    std::int64_t ticket = 0;
    std::atomic<bool> cancelled{false};
    std::atomic<bool> done{false};
    std::mutex mutex;
    std::condition_variable packingArrived;
    std::optional<std::string> packing;
    std::thread thread;
};

void runJob(Job& job, const json& spec, const LabRunner& laboratory, Outbox& outbox) {
    std::optional<Clock::time_point> lastProgress;
    lab::LabHooks hooks;
    hooks.progress = [&](const lab::LabProgress& progress) {
        const Clock::time_point now = Clock::now();
        if (lastProgress && now - *lastProgress < kProgressInterval) return;
        lastProgress = now;
        outbox.post(
            Tag::progress,
            {{"ticket", job.ticket}, {"phase", progress.phase}, {"percent", progress.percent}});
    };
    hooks.cancelled = [&job] { return job.cancelled.load(); };
    hooks.loadPacking = [&](const std::string& key) {
        outbox.post(Tag::loadPacking, {{"ticket", job.ticket}, {"key", key}});
        std::unique_lock lock(job.mutex);
        job.packingArrived.wait(lock, [&] { return job.packing || job.cancelled; });
        return job.packing.value_or(std::string());
    };
    hooks.storePacking = [&](const lab::StoredPacking& packing) {
        outbox.post(Tag::storePacking, {{"ticket", job.ticket}, {"packing", packingJson(packing)}});
    };
    json answer = {{"ticket", job.ticket}};
    try {
        answer["result"] = laboratory(spec, hooks);
    } catch (const std::exception& error) {
        answer["what"] = error.what();
    } catch (...) {
        answer["thrown"] = true;
    }
    outbox.post(Tag::result, answer);
    job.done = true;
}

}  // namespace

void serveRuns(mpi::Session& session, const LabRunner& laboratory, int slots) {
    Outbox outbox;
    std::map<std::int64_t, std::unique_ptr<Job>> jobs;
    outbox.post(Tag::hello, {{"slots", slots}});
    Clock::time_point lastHeartbeat = Clock::now();
    bool stopping = false;
    const auto wake = [](Job& job) {
        std::lock_guard lock(job.mutex);
        job.packingArrived.notify_all();
    };
    for (;;) {
        auto sending = outbox.take();
        for (auto& [tag, bytes] : sending)
            session.send(0, tag, std::move(bytes));
        const std::size_t pending = session.progressSends();
        bool received = false;
        while (auto message = session.receive()) {
            received = true;
            if (message->source != 0) continue;
            const json body = decode(message->bytes);
            if (!body.is_object() ||
                (body.contains("ticket") && !body["ticket"].is_number_integer()))
                continue;
            if (message->tag == Tag::stop) {
                stopping = true;
                continue;
            }
            if (!body.contains("ticket")) continue;
            const std::int64_t ticket = body.at("ticket").get<std::int64_t>();
            if (message->tag == Tag::run && !stopping) {
                auto job = std::make_unique<Job>();
                job->ticket = ticket;
                Job& started = *job;
                jobs[ticket] = std::move(job);
                started.thread =
                    std::thread([&started, spec = body.at("spec"), &laboratory, &outbox] {
                        runJob(started, spec, laboratory, outbox);
                    });
                continue;
            }
            const auto found = jobs.find(ticket);
            if (found == jobs.end()) continue;
            Job& job = *found->second;
            if (message->tag == Tag::cancel) {
                job.cancelled = true;
                wake(job);
            } else if (message->tag == Tag::packing) {
                std::lock_guard lock(job.mutex);
                job.packing = body.value("text", std::string());
                job.packingArrived.notify_all();
            }
        }
        for (auto it = jobs.begin(); it != jobs.end();) {
            if (stopping && !it->second->cancelled) {
                it->second->cancelled = true;
                wake(*it->second);
            }
            if (it->second->done) {
                it->second->thread.join();
                it = jobs.erase(it);
            } else {
                ++it;
            }
        }
        if (stopping && jobs.empty() && pending == 0 && outbox.empty()) return;
        if (Clock::now() - lastHeartbeat >= kHeartbeat) {
            outbox.post(Tag::heartbeat, json::object());
            lastHeartbeat = Clock::now();
        }
        if (sending.empty() && !received) std::this_thread::sleep_for(kIdleSleep);
    }
}

}  // namespace graincal::service::ranks
