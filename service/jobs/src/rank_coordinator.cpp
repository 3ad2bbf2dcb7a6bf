#include "rank_coordinator.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "graincal/jobs/log.hpp"
#include "rank_messages.hpp"

namespace graincal::service::ranks {
namespace {

using nlohmann::json;

constexpr auto kHelloWait = std::chrono::seconds(60);
constexpr auto kStopFlush = std::chrono::seconds(2);
// How long a ticket's thread sleeps between looks at its cancellation hook.
constexpr auto kCancelPoll = std::chrono::milliseconds(50);

// A remote laboratory that threw something other than an exception: thrown again here, so the
// pool words the failure exactly as it does for a local one.
struct NotAnException {};

json resultOf(const json& message) {
    if (message.contains("result")) return message.at("result");
    if (message.contains("what")) throw std::runtime_error(message.at("what").get<std::string>());
    throw NotAnException{};
}

}  // namespace

struct Coordinator::Ticket {
    int rank = 0;
    std::deque<std::pair<int, json>> inbox;
};

Coordinator::Coordinator(mpi::Session& session, std::chrono::milliseconds runTimeout,
                         LabRunner local)
    : session_(session), runTimeout_(runTimeout), local_(std::move(local)) {
    ranks_.resize(static_cast<std::size_t>(session_.size()));
    communication_ = std::thread([this] { communicate(); });
    std::unique_lock lock(mutex_);
    const auto everyoneSaidHello = [this] {
        for (std::size_t rank = 1; rank < ranks_.size(); ++rank)
            if (ranks_[rank].slots == 0) return false;
        return true;
    };
    changed_.wait_for(lock, kHelloWait, everyoneSaidHello);
    for (std::size_t rank = 1; rank < ranks_.size(); ++rank) {
        if (ranks_[rank].slots == 0) {
            ranks_[rank].lost = true;
            logLine("rank " + std::to_string(rank) + " never said hello; it gets no runs");
        }
        slots_ += ranks_[rank].slots;
    }
}

Coordinator::~Coordinator() {
    {
        std::lock_guard lock(mutex_);
        for (std::size_t rank = 1; rank < ranks_.size(); ++rank) {
            if (!ranks_[rank].lost)
                outgoing_.push_back({static_cast<int>(rank), Tag::stop, encode(json::object())});
        }
        stopping_ = true;
    }
    communication_.join();
}

int Coordinator::lostRanks() const {
    std::lock_guard lock(mutex_);
    int lost = 0;
    for (std::size_t rank = 1; rank < ranks_.size(); ++rank)
        lost += ranks_[rank].lost ? 1 : 0;
    return lost;
}

void Coordinator::post(int destination, int tag, const json& message) {
    std::lock_guard lock(mutex_);
    outgoing_.push_back({destination, tag, encode(message)});
}

int Coordinator::acquireSlot(std::unique_lock<std::mutex>& lock) {
    int chosen = -1;
    changed_.wait(lock, [&] {
        chosen = -1;
        bool anyLive = false;
        for (std::size_t rank = 1; rank < ranks_.size(); ++rank) {
            const Rank& state = ranks_[rank];
            if (state.lost) continue;
            anyLive = true;
            if (state.busy >= state.slots) continue;
            // The least busy rank first, so runs spread over the ranks before doubling up.
            if (chosen < 0 || state.busy < ranks_[static_cast<std::size_t>(chosen)].busy)
                chosen = static_cast<int>(rank);
        }
        return chosen >= 0 || !anyLive;
    });
    if (chosen >= 0) {
        Rank& state = ranks_[static_cast<std::size_t>(chosen)];
        // Time a rank spent idle is not silence about a run.
        if (state.busy++ == 0) state.lastHeard = Clock::now();
    }
    return chosen;
}

json Coordinator::run(const json& spec, const lab::LabHooks& hooks) {
    for (;;) {
        std::unique_lock lock(mutex_);
        const int rank = acquireSlot(lock);
        if (rank < 0) {
            lock.unlock();
            return local_(spec, hooks);
        }
        Ticket ticket{.rank = rank, .inbox = {}};
        const std::int64_t id = nextTicket_++;
        tickets_[id] = &ticket;
        outgoing_.push_back({rank, Tag::run, encode({{"ticket", id}, {"spec", spec}})});
        Rank& state = ranks_[static_cast<std::size_t>(rank)];
        std::optional<json> answer;
        std::optional<Clock::time_point> cancelSentAt;
        bool givenUp = false;
        try {
            while (!answer && !state.lost && !givenUp) {
                changed_.wait_for(lock, kCancelPoll,
                                  [&] { return !ticket.inbox.empty() || state.lost; });
                auto inbox = std::exchange(ticket.inbox, {});
                lock.unlock();
                // The hooks run on this thread, as they would for a run on it.
                for (auto& [tag, message] : inbox) {
                    if (tag == Tag::progress && hooks.progress) {
                        hooks.progress({.phase = message.at("phase").get<std::string>(),
                                        .percent = message.at("percent").get<double>()});
                    } else if (tag == Tag::loadPacking) {
                        const std::string text =
                            hooks.loadPacking
                                ? hooks.loadPacking(message.at("key").get<std::string>())
                                : std::string();
                        post(rank, Tag::packing, {{"ticket", id}, {"text", text}});
                    } else if (tag == Tag::storePacking && hooks.storePacking) {
                        hooks.storePacking(packingFromJson(message.at("packing")));
                    } else if (tag == Tag::result) {
                        answer = std::move(message);
                    }
                }
                if (!answer && !cancelSentAt && hooks.cancelled && hooks.cancelled()) {
                    post(rank, Tag::cancel, {{"ticket", id}});
                    cancelSentAt = Clock::now();
                }
                // A live rank whose run ignores the stop (an endless loop between two looks
                // at the hook) keeps sending heartbeats, so silence never gives it up: the run
                // is, once the rank has had the silence limit to stop it. The rank's slot stays
                // taken, since its thread is still in the run.
                givenUp = !answer && cancelSentAt && Clock::now() - *cancelSentAt > runTimeout_;
                lock.lock();
            }
        } catch (...) {
            if (!lock.owns_lock()) lock.lock();
            tickets_.erase(id);
            --state.busy;
            changed_.notify_all();
            throw;
        }
        tickets_.erase(id);
        if (givenUp) {
            lock.unlock();
            logLine("rank " + std::to_string(rank) + " did not stop a run within " +
                    std::to_string(runTimeout_.count()) + " ms of being asked; giving the run up");
            return {{"status", "failed"},
                    {"reason", "rank " + std::to_string(rank) +
                                   " did not stop the run when asked; its slot is given up"},
                    {"reason_code", "timeout"}};
        }
        if (answer) {
            --state.busy;
            changed_.notify_all();
            lock.unlock();
            return resultOf(*answer);
        }
        logLine("rank " + std::to_string(rank) +
                " lost with a run on it; handing the run out again");
    }
}

void Coordinator::route(mpi::Message message) {
    std::lock_guard lock(mutex_);
    if (message.source <= 0 || static_cast<std::size_t>(message.source) >= ranks_.size()) return;
    Rank& state = ranks_[static_cast<std::size_t>(message.source)];
    if (state.lost) return;
    state.lastHeard = Clock::now();
    json body = decode(message.bytes);
    if (!body.is_object()) return;
    if (body.contains("ticket") && !body["ticket"].is_number_integer()) return;
    if (message.tag == Tag::hello) {
        state.slots = body["slots"].is_number_integer() ? std::max(1, body["slots"].get<int>()) : 1;
        changed_.notify_all();
        return;
    }
    if (message.tag == Tag::heartbeat || !body.contains("ticket")) return;
    const auto found = tickets_.find(body.at("ticket").get<std::int64_t>());
    // A ticket that is gone (its run was handed out again) or belongs to another rank: stale.
    if (found == tickets_.end() || found->second->rank != message.source) return;
    found->second->inbox.emplace_back(message.tag, std::move(body));
    changed_.notify_all();
}

void Coordinator::giveUpSilentRanks() {
    std::lock_guard lock(mutex_);
    const Clock::time_point now = Clock::now();
    for (std::size_t rank = 1; rank < ranks_.size(); ++rank) {
        Rank& state = ranks_[rank];
        if (state.lost || state.busy == 0 || now - state.lastHeard <= runTimeout_) continue;
        state.lost = true;
        logLine("rank " + std::to_string(rank) + " silent for more than " +
                std::to_string(runTimeout_.count()) + " ms with a run; giving it up");
        changed_.notify_all();
    }
}

void Coordinator::communicate() {
    std::optional<Clock::time_point> stopDeadline;
    for (;;) {
        std::deque<Outgoing> sending;
        {
            std::lock_guard lock(mutex_);
            sending.swap(outgoing_);
            if (stopping_ && !stopDeadline) stopDeadline = Clock::now() + kStopFlush;
        }
        for (Outgoing& out : sending)
            session_.send(out.destination, out.tag, std::move(out.bytes));
        const std::size_t pending = session_.progressSends();
        if (stopDeadline && (pending == 0 || Clock::now() > *stopDeadline)) return;
        bool received = false;
        while (auto message = session_.receive()) {
            route(std::move(*message));
            received = true;
        }
        giveUpSilentRanks();
        if (sending.empty() && !received) std::this_thread::sleep_for(kIdleSleep);
    }
}

}  // namespace graincal::service::ranks
