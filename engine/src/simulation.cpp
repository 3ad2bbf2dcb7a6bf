#include "graincal/engine/simulation.hpp"

#include "contact_loop.hpp"
#include "gather.hpp"
#include "particle_order.hpp"
#include "time_step.hpp"
#include "verlet_list.hpp"
#include "worker_pool.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace graincal {

namespace {

template <class Variant>
struct TablesFor;
template <class... Laws>
struct TablesFor<std::variant<Laws...>> {
    using type = std::variant<std::vector<typename Laws::Parameters>...>;
};
using LawTables = TablesFor<ContactLaw>::type;

void require(bool ok, const std::string& field, const std::string& allowed, double value) {
    if (!ok || std::isnan(value)) throw InvalidParameter(field, allowed, value);
}

double sign(double x) {
    return double(x > 0.0) - double(x < 0.0);
}

const char* axisName(int axis) {
    return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

}  // namespace

const char* failureKindName(FailureKind kind) {
    switch (kind) {
        case FailureKind::NotFinite:
            return "not_finite";
        case FailureKind::ParticleEscaped:
            return "particle_escaped";
        case FailureKind::ExcessiveOverlap:
            return "excessive_overlap";
        case FailureKind::NoEquilibrium:
            return "no_equilibrium";
        case FailureKind::Cancelled:
            return "cancelled";
    }
    return "unknown";
}

template <int D>
void SimulationSettings<D>::validate() const {
    require(rollingViscousDamping >= 0 && rollingViscousDamping <= 1, "rolling_viscous_damping",
            "[0, 1]", rollingViscousDamping);
    require(cundallDamping >= 0 && cundallDamping < 1, "cundall_damping", "[0, 1)", cundallDamping);
    require(timeStepSafety > 0 && timeStepSafety <= 1, "time_step_safety", "(0, 1]",
            timeStepSafety);
    require(fixedTimeStep >= 0 && std::isfinite(fixedTimeStep), "time_step_s",
            "0 (estimated) or (0, inf) s", fixedTimeStep);
    require(timeStepInterval >= 1, "time_step_interval", "[1, inf) steps", timeStepInterval);
    require(verletSkin >= 0 && std::isfinite(verletSkin), "verlet_skin_m",
            "0 (automatic) or (0, inf) m", verletSkin);
    require(thickness >= 0 && std::isfinite(thickness), "thickness_m",
            "0 (1.01 x largest diameter) or (0, inf) m", thickness);
    require(checkInterval >= 1, "check_interval", "[1, inf) steps", checkInterval);
    require(overlapLimit > 0 && overlapLimit <= 2, "overlap_limit", "(0, 2]", overlapLimit);
    require(gravity.allFinite(), "gravity", "finite", gravity.norm());
    require(threads >= 1 && threads <= maxThreads, "threads", "[1, 256]", threads);
}

namespace detail {

/// Whether a step splits its passes over the threads. It does unless, over the last window of
/// split steps, the workers took less than a third of their share of the chunks: their cores are
/// busy with other runs, and the caller doing every chunk through the shares and the gather is
/// slower than the one-thread loop (by about a fifth). Then the next `pause` steps take that
/// loop, and a window looks again. Which loop a step takes changes no result.
///
/// The pause starts at one window and doubles with every absent window in a row, up to 1024
/// steps; a window with the workers there starts it over. A worker the system took off its core
/// for a few ms (another process's time slice: two thirds of a 64-step window on a small sample)
/// so costs 64 one-thread steps, not 1024. With a fixed 1024 the 2-core bench's 3D bed ran about
/// one step in twenty on one thread on a held machine (perf) and its two-thread figure spread over
/// 20.7-26.1 M particle-steps/s in three runs. A run whose other core stays busy still settles at
/// the longest pause.
struct SplitChoice {
    static constexpr int window = 64, shortestPause = 64, longestPause = 1024;
    bool splitting = true;
    int stepsLeft = window;
    int pause = shortestPause;                ///< the next pause's length
    std::uint64_t chunks = 0, byWorkers = 0;  ///< of the current window

    bool next(int threads) {
        if (stepsLeft == 0) {
            if (!splitting) {
                splitting = true;  // the pause is over: look again
                stepsLeft = window;
            } else if (3 * byWorkers * std::uint64_t(threads) <
                       chunks * std::uint64_t(threads - 1)) {
                splitting = false;
                stepsLeft = pause;
                pause = std::min(2 * pause, longestPause);
            } else {
                pause = shortestPause;
                stepsLeft = window;
            }
            chunks = byWorkers = 0;
        }
        --stepsLeft;
        return splitting;
    }
};

/// The pool of a simulation, started at its first pass on more than one thread. A copy of the
/// simulation starts threads of its own: threads are not state.
struct PoolSlot {
    std::unique_ptr<WorkerPool> pool;
    PoolSlot() = default;
    PoolSlot(const PoolSlot&) {}
    PoolSlot& operator=(const PoolSlot&) { return *this; }
};

}  // namespace detail

template <int D>
struct Simulation<D>::Impl {
    detail::ParticleOrder<D> order;
    detail::VerletList<D> verlet;
    std::vector<ContactState<D>> pairs;
    std::vector<ContactState<D>> wallPairs;
    detail::Incidence incidence;
    detail::Split split;
    std::vector<detail::GrainShare<D>> grainShares;
    std::vector<typename Space<D>::Ang> grainRolling;
    std::vector<detail::WallShare<D>> wallShares;
    std::vector<detail::StiffnessShare<D>> pairStiffness;
    std::vector<detail::StiffnessShare<D>> wallStiffness;
    LawTables lawTables;
    std::vector<ElasticPlasticRolling::Parameters> rollingTable;
    bool rolling = false;
    bool tablesValid = false;
    detail::StiffnessSums<D> sums;
    double maxDisplacement2 = 0.0;
    std::vector<double> chunkMaxDisplacement2;
    /// Each part's seconds in the contact and the integrate passes of the split steps since the
    /// last rebalance.
    std::vector<double> contactSeconds, integrateSeconds;
    int stepsTimed = 0;
    static constexpr int rebalanceEvery = 128;  ///< split steps
    detail::PoolSlot threads;
    detail::SplitChoice splitChoice;
    int stepThreads = 1;  ///< the threads the passes of this step are split over

    /// Calls work(k) for each chunk k in [0, chunks), on the pool's threads, each chunk on
    /// whichever thread takes it.
    template <class F>
    void forChunks(int threadCount, std::uint32_t chunks, F&& work) {
        if (!threads.pool || threads.pool->threads() != threadCount)
            threads.pool = std::make_unique<detail::WorkerPool>(threadCount);
        splitChoice.byWorkers += threads.pool->run(chunks, work);
        splitChoice.chunks += chunks;
    }
    // What particles(), pairContacts() and wallContacts() show: the state in id order, made when
    // first asked for after a change.
    Particles<D> particlesById;
    std::vector<ContactState<D>> pairsById;
    std::vector<ContactState<D>> wallPairsById;
    bool particlesByIdFresh = false;
    bool contactsByIdFresh = false;
};

template <int D>
Simulation<D>::Simulation(const SimulationSettings<D>& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
    settings_.validate();
}

template <int D>
Simulation<D>::~Simulation() = default;
template <int D>
Simulation<D>::Simulation(Simulation&&) noexcept = default;
template <int D>
Simulation<D>& Simulation<D>::operator=(Simulation&&) noexcept = default;
template <int D>
Simulation<D>::Simulation(const Simulation& other)
    : settings_(other.settings_),
      particles_(other.particles_),
      walls_(other.walls_),
      materials_(other.materials_),
      impl_(std::make_unique<Impl>(*other.impl_)),
      failure_(other.failure_),
      time_(other.time_),
      dt_(other.dt_),
      previousDt_(other.previousDt_),
      skin_(other.skin_),
      maxRadius_(other.maxRadius_),
      steps_(other.steps_) {}

template <int D>
int Simulation<D>::addMaterial(const Material& material) {
    material.validate();
    materials_.push_back(material);
    impl_->tablesValid = false;
    return int(materials_.size() - 1);
}

template <int D>
void Simulation<D>::setMaterial(int id, const Material& material) {
    if (id < 0 || id >= int(materials_.size()))
        throw std::out_of_range("setMaterial: no material " + std::to_string(id));
    material.validate();
    materials_[id] = material;
    impl_->tablesValid = false;
}

template <int D>
const Material& Simulation<D>::material(int id) const {
    return materials_.at(id);
}

template <int D>
int Simulation<D>::addParticle(const Vec& position, double radius, int material,
                               const Vec& velocity) {
    require(radius > 0 && std::isfinite(radius), "particle.radius", "(0, inf) m", radius);
    if (material < 0 || material >= int(materials_.size()))
        throw std::out_of_range("addParticle: no material " + std::to_string(material));
    if (!Space<D>::finite(position) || !Space<D>::finite(velocity))
        throw std::invalid_argument("addParticle: position and velocity must be finite");
    const double mass =
        4.0 / 3.0 * std::numbers::pi * radius * radius * radius * materials_[material].density;
    auto& p = particles_;
    p.position.push_back(position);
    p.velocity.push_back(velocity);
    p.angularVelocity.push_back(Space<D>::zeroAng());
    p.force.push_back(Vec::Zero());
    p.torque.push_back(Space<D>::zeroAng());
    p.radius.push_back(radius);
    p.mass.push_back(mass);
    p.inverseMass.push_back(1.0 / mass);
    p.inverseInertia.push_back(1.0 / (0.4 * mass * radius * radius));
    p.material.push_back(std::uint16_t(material));
    p.blocked.push_back(0);
    impl_->order.append();
    maxRadius_ = std::max(maxRadius_, radius);
    impl_->verlet.invalidate();
    changed();
    return int(p.size() - 1);
}

template <int D>
void Simulation<D>::requireParticle(std::size_t particle, const char* what) const {
    if (particle >= particles_.size())
        throw std::out_of_range(std::string(what) + ": no particle " + std::to_string(particle));
}

template <int D>
void Simulation<D>::requireWall(int wall, const char* what) const {
    if (wall < 0 || wall >= int(walls_.size()))
        throw std::out_of_range(std::string(what) + ": no wall " + std::to_string(wall));
}

template <int D>
void Simulation<D>::blockDofs(std::size_t particle, std::uint8_t mask) {
    requireParticle(particle, "blockDofs");
    particles_.blocked[impl_->order.slotOf(particle)] |= mask;
    changed();
}

template <int D>
void Simulation<D>::setAngularVelocity(std::size_t particle, const Ang& omega) {
    requireParticle(particle, "setAngularVelocity");
    particles_.angularVelocity[impl_->order.slotOf(particle)] = omega;
    changed();
}

template <int D>
void Simulation<D>::setVelocity(std::size_t particle, const Vec& velocity) {
    requireParticle(particle, "setVelocity");
    particles_.velocity[impl_->order.slotOf(particle)] = velocity;
    changed();
}

template <int D>
void Simulation<D>::scaleRadii(double factor) {
    require(factor > 0 && std::isfinite(factor), "radius_scale", "(0, inf)", factor);
    auto& p = particles_;
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.radius[i] *= factor;
        p.mass[i] *= factor * factor * factor;
        p.inverseMass[i] = 1.0 / p.mass[i];
        p.inverseInertia[i] = 1.0 / p.inertia(i);
    }
    maxRadius_ *= factor;
    impl_->verlet.invalidate();
    changed();
}

template <int D>
int Simulation<D>::addWall(int axis, WallSide side, double position, int material) {
    if (axis < 0 || axis >= D)
        throw InvalidParameter("wall.axis", D == 2 ? "{0, 1}" : "{0, 1, 2}", axis);
    if (material < 0 || material >= int(materials_.size()))
        throw std::out_of_range("addWall: no material " + std::to_string(material));
    Wall<D> wall;
    wall.axis = axis;
    wall.side = side;
    wall.position = position;
    wall.material = std::uint16_t(material);
    walls_.push_back(wall);
    impl_->verlet.invalidate();
    return int(walls_.size() - 1);
}

template <int D>
void Simulation<D>::fixWall(int wall) {
    requireWall(wall, "fixWall");
    walls_[wall].control = WallControl::Fixed;
    walls_[wall].velocity = 0.0;
}

template <int D>
void Simulation<D>::setWallVelocity(int wall, double velocity) {
    requireWall(wall, "setWallVelocity");
    require(std::isfinite(velocity), "wall.velocity", "finite m/s", velocity);
    walls_[wall].control = WallControl::Velocity;
    walls_[wall].velocity = velocity;
}

template <int D>
void Simulation<D>::setWallStressGoal(int wall, double stress, const StressServo& servo) {
    requireWall(wall, "setWallStressGoal");
    require(stress >= 0 && std::isfinite(stress), "wall.goal_stress", "[0, inf) Pa", stress);
    require(servo.gain > 0 && servo.gain <= 1, "servo.gain", "(0, 1]", servo.gain);
    require(servo.integralGain >= 0 && servo.integralGain <= servo.gain, "servo.integral_gain",
            "[0, gain]", servo.integralGain);
    require(servo.smoothing >= 0 && servo.smoothing < 1, "servo.smoothing", "[0, 1)",
            servo.smoothing);
    require(servo.maxSpeed > 0 && std::isfinite(servo.maxSpeed), "servo.max_speed", "(0, inf) m/s",
            servo.maxSpeed);
    auto& w = walls_[wall];
    if (w.control != WallControl::Stress) {
        w.velocity = 0.0;
        w.servoIntegral = 0.0;
    }
    w.control = WallControl::Stress;
    w.servo = servo;
    w.servo.goalStress = stress;
}

template <int D>
void Simulation<D>::setWallStressGoal(int wall, double stress) {
    requireWall(wall, "setWallStressGoal");
    setWallStressGoal(wall, stress, walls_[wall].servo);
}

template <int D>
void Simulation<D>::setGravity(const Vec& gravity) {
    require(gravity.allFinite(), "gravity", "finite", gravity.norm());
    settings_.gravity = gravity;
}

template <int D>
void Simulation<D>::setCundallDamping(double lambda) {
    require(lambda >= 0 && lambda < 1, "cundall_damping", "[0, 1)", lambda);
    settings_.cundallDamping = lambda;
}

template <int D>
void Simulation<D>::fail(FailureKind kind, const std::string& message) {
    if (!failure_) failure_ = RunFailure{kind, message, steps_, time_};
}

template <int D>
std::int64_t Simulation<D>::verletRebuilds() const {
    return impl_->verlet.rebuilds();
}

template <int D>
void Simulation<D>::changed() {
    impl_->particlesByIdFresh = false;
    impl_->contactsByIdFresh = false;
}

template <int D>
const Particles<D>& Simulation<D>::particles() const {
    Impl& m = *impl_;
    if (!m.particlesByIdFresh) m.order.inIdOrder(particles_, m.particlesById);
    m.particlesByIdFresh = true;
    return m.particlesById;
}

namespace {

template <int D, class Impl>
void contactsById(Impl& m, std::size_t walls) {
    if (m.contactsByIdFresh) return;
    m.order.pairsInIdOrder(m.pairs, m.pairsById);
    m.order.wallPairsInIdOrder(m.wallPairs, walls, m.wallPairsById);
    m.contactsByIdFresh = true;
}

}  // namespace

template <int D>
const std::vector<ContactState<D>>& Simulation<D>::pairContacts() const {
    contactsById<D>(*impl_, walls_.size());
    return impl_->pairsById;
}

template <int D>
const std::vector<ContactState<D>>& Simulation<D>::wallContacts() const {
    contactsById<D>(*impl_, walls_.size());
    return impl_->wallPairsById;
}

namespace {

template <int D, class Law>
std::vector<typename Law::Parameters> lawTable(const std::vector<Material>& materials,
                                               const LawOptions& options) {
    std::vector<typename Law::Parameters> table;
    table.reserve(materials.size() * materials.size());
    for (const auto& a : materials)
        for (const auto& b : materials)
            table.push_back(Law::combine(a, b, options));
    return table;
}

}  // namespace

template <int D>
double Simulation<D>::timeStep() {
    if (dt_ > 0.0) return dt_;
    if (settings_.fixedTimeStep > 0.0) return dt_ = settings_.fixedTimeStep;
    // Before anything is known of the contacts: the P-wave step of the smallest particle.
    double smallest = detail::unbounded;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        const Material& m = materials_[particles_.material[i]];
        smallest = std::min(smallest, particles_.radius[i] * std::sqrt(m.density / m.youngModulus));
    }
    dt_ = settings_.timeStepSafety * (std::isfinite(smallest) ? smallest : 1e-6);
    return dt_;
}

namespace {

/// The critical time step of the contacts just summed (stiffnessTimeStep), and of the hardest
/// impact the smallest particle could make at twice the fastest speed now, with a grain or a wall.
template <int D, class Law>
double criticalTimeStep(const Particles<D>& p, const detail::ParticleOrder<D>& order,
                        const std::vector<Wall<D>>& walls, const detail::StiffnessSums<D>& sums,
                        const std::vector<typename Law::Parameters>& table,
                        std::size_t materialCount, const LawOptions& lawOptions) {
    const std::size_t n = p.size();
    double critical = detail::stiffnessTimeStep<D>(p, sums);
    double speed = 0.0;
    std::size_t smallest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        speed = std::max(speed, p.velocity[i].squaredNorm());
        // The first smallest in id order, as if the grains had never moved.
        if (p.radius[i] < p.radius[smallest] ||
            (p.radius[i] == p.radius[smallest] && order.idAt(i) < order.idAt(smallest)))
            smallest = i;
    }
    speed = std::sqrt(speed);
    double wallSpeed = 0.0;
    for (const auto& w : walls)
        wallSpeed = std::max(wallSpeed, std::abs(w.velocity));
    if (n > 0) {
        const double r = p.radius[smallest], mass = p.mass[smallest];
        const std::size_t mat = p.material[smallest];
        const std::size_t nm = materialCount;
        critical =
            std::min(critical, detail::impactTimeStep<Law>(table[mat * nm + mat], r, r, 0.5 * r,
                                                           0.5 * mass, 2.0 * speed));
        for (const auto& w : walls)
            critical =
                std::min(critical, detail::impactTimeStep<Law>(table[mat * nm + w.material], r, r,
                                                               lawOptions.wallEffectiveRadius(r),
                                                               mass, speed + wallSpeed));
    }
    return critical;
}

struct Finding {
    FailureKind kind;
    std::string message;
};

template <int D>
std::optional<Finding> nonFiniteParticle(const Particles<D>& p, std::int64_t step) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!Space<D>::finite(p.position[i]) || !Space<D>::finite(p.velocity[i])) {
            std::ostringstream out;
            out << "particle " << i << " has a non-finite position or velocity (NaN or inf) at "
                << "step " << step << ": the time step is too large for the contact stiffness";
            return Finding{FailureKind::NotFinite, out.str()};
        }
    }
    return std::nullopt;
}

template <int D>
std::optional<Finding> escapedParticle(const Particles<D>& p, const std::vector<Wall<D>>& walls,
                                       std::int64_t step, double time) {
    for (std::size_t wi = 0; wi < walls.size(); ++wi) {
        const auto& w = walls[wi];
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (w.inward() * (p.position[i][w.axis] - w.position) < 0.0) {
                std::ostringstream out;
                out << "particle " << i << " escaped through the "
                    << (w.side == WallSide::Lower ? "lower " : "upper ") << axisName(w.axis)
                    << " wall (wall " << wi << ") at step " << step << ", t = " << time
                    << " s: its centre is beyond the wall plane";
                return Finding{FailureKind::ParticleEscaped, out.str()};
            }
        }
    }
    return std::nullopt;
}

template <int D>
std::optional<Finding> excessiveOverlap(const Particles<D>& p,
                                        const std::vector<ContactState<D>>& pairs,
                                        const std::vector<ContactState<D>>& wallPairs, double limit,
                                        std::int64_t step) {
    for (const auto& c : pairs) {
        if (c.overlap > limit * std::min(p.radius[c.first], p.radius[c.second])) {
            std::ostringstream out;
            out << "particles " << c.first << " and " << c.second << " overlap by "
                << c.overlap / std::min(p.radius[c.first], p.radius[c.second]) * 100
                << " % of the smaller radius (limit " << limit * 100 << " %) at step " << step
                << ": the particles are too soft for the load or the time step is too large";
            return Finding{FailureKind::ExcessiveOverlap, out.str()};
        }
    }
    for (const auto& c : wallPairs) {
        if (c.overlap > limit * p.radius[c.first]) {
            std::ostringstream out;
            out << "particle " << c.first << " overlaps wall " << c.second << " by "
                << c.overlap / p.radius[c.first] * 100 << " % of its radius (limit " << limit * 100
                << " %) at step " << step
                << ": the particles are too soft for the load or the time step is too large";
            return Finding{FailureKind::ExcessiveOverlap, out.str()};
        }
    }
    return std::nullopt;
}

}  // namespace

template <int D>
void Simulation<D>::prepareContactTables() {
    Impl& m = *impl_;
    std::visit(
        [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            m.lawTables = lawTable<D, Law>(materials_, settings_.lawOptions);
        },
        settings_.contactLaw);
    m.rollingTable.clear();
    m.rolling = false;
    for (const auto& a : materials_)
        for (const auto& b : materials_) {
            m.rollingTable.push_back(
                ElasticPlasticRolling::combine(a, b, settings_.rollingViscousDamping));
            m.rolling = m.rolling || m.rollingTable.back().coefficient > 0.0;
        }
    m.tablesValid = true;
}

template <int D>
void Simulation<D>::refreshNeighbours() {
    Impl& m = *impl_;
    if (m.verlet.stale(m.maxDisplacement2, skin_, walls_)) {
        m.verlet.rebuild(particles_, m.order, walls_, skin_, m.pairs, m.wallPairs);
        if (settings_.threads > 1) {
            m.incidence.rebuild(particles_.size(), m.pairs, m.wallPairs);
            m.split.rebuild(settings_.threads, particles_.size(), walls_.size(), m.pairs,
                            m.wallPairs);
            m.contactSeconds.assign(std::size_t(settings_.threads), 0.0);
            m.integrateSeconds.assign(std::size_t(settings_.threads), 0.0);
            m.stepsTimed = 0;
        }
        m.maxDisplacement2 = 0.0;
    }
}

template <int D>
void Simulation<D>::prepareContactPass(bool estimateTimeStep) {
    Impl& m = *impl_;
    auto& p = particles_;
    if (m.stepThreads == 1) {
        // The contacts add onto the grains and walls (OntoBodies): from zero.
        std::fill(p.force.begin(), p.force.end(), Vec::Zero());
        std::fill(p.torque.begin(), p.torque.end(), Space<D>::zeroAng());
        for (auto& w : walls_) {
            w.normalForce = 0.0;
            w.contactStiffness = 0.0;
            w.force.setZero();
        }
        if (estimateTimeStep) {
            m.sums.translation.assign(p.size(), Vec::Zero());
            m.sums.rotation.assign(p.size(), Space<D>::zeroAng());
        }
        return;
    }
    // Every share is written by the contact pass before it is read: sizes only.
    m.grainShares.resize(2 * m.pairs.size());
    m.grainRolling.resize(m.rolling ? 2 * m.pairs.size() : 0);
    m.wallShares.resize(m.wallPairs.size());
    if (estimateTimeStep) {
        m.pairStiffness.resize(m.pairs.size());
        m.wallStiffness.resize(m.wallPairs.size());
        m.sums.translation.resize(particles_.size());
        m.sums.rotation.resize(particles_.size());
    }
}

template <int D>
double Simulation<D>::contactForces(double dt, bool estimateTimeStep) {
    Impl& m = *impl_;
    const auto& p = particles_;
    const int parts = m.stepThreads;
    double nextDt = dt;
    std::visit(
        [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            const auto& table = std::get<std::vector<typename Law::Parameters>>(m.lawTables);
            const detail::ContactTables<D, Law> tables{
                table, m.rollingTable, materials_.size(), settings_.lawOptions.slider,
                settings_.lawOptions.wallEffectiveRadius(1.0)};
            // The law, tangential model, rolling and whether to sum stiffnesses are template
            // arguments: the loops over pairs and walls are compiled once per combination.
            auto run = [&](auto rollingTag, auto stiffnessTag) {
                using Rolling = decltype(rollingTag);
                constexpr bool stiffness = decltype(stiffnessTag)::value;
                std::visit(
                    [&](const auto& model) {
                        using Model = std::decay_t<decltype(model)>;
                        const std::size_t np = m.pairs.size(), nw = m.wallPairs.size();
                        if (parts == 1) {
                            detail::OntoBodies<D, stiffness> sink{particles_.force.data(),
                                                                  particles_.torque.data(),
                                                                  walls_.data(), &m.sums};
                            detail::particleContacts<D, Law, Model, Rolling, stiffness>(
                                p, m.pairs.data(), 0, np, tables, dt, sink);
                            detail::wallContacts<D, Law, Model, Rolling, stiffness>(
                                p, walls_, m.wallPairs.data(), 0, nw, tables, dt, sink);
                            return;
                        }
                        detail::SplitSink<D, stiffness> sink{
                            particles_.force.data(), particles_.torque.data(),
                            m.split.shared.data(),   m.incidence.slot.data(),
                            m.grainShares.data(),    m.rolling ? m.grainRolling.data() : nullptr,
                            m.wallShares.data(),     m.pairStiffness.data(),
                            m.wallStiffness.data()};
                        // Part k's pairs, then its walls': each part clears and adds onto its
                        // own grains only, and writes the shares of its own entries.
                        const detail::Split& split = m.split;
                        m.forChunks(parts, std::uint32_t(parts), [&](std::uint32_t k) {
                            const auto start = std::chrono::steady_clock::now();
                            const std::uint32_t begin = split.grainBegin[k],
                                                end = split.grainBegin[k + 1];
                            std::fill(particles_.force.begin() + begin,
                                      particles_.force.begin() + end, Vec::Zero());
                            std::fill(particles_.torque.begin() + begin,
                                      particles_.torque.begin() + end, Space<D>::zeroAng());
                            detail::particleContacts<D, Law, Model, Rolling, stiffness>(
                                p, m.pairs.data(), split.pairBegin[k], split.pairBegin[k + 1],
                                tables, dt, sink);
                            for (const auto& [from, to] : split.wallRanges[k])
                                detail::wallContacts<D, Law, Model, Rolling, stiffness>(
                                    p, walls_, m.wallPairs.data(), from, to, tables, dt, sink);
                            m.contactSeconds[k] += std::chrono::duration<double>(
                                                       std::chrono::steady_clock::now() - start)
                                                       .count();
                        });
                    },
                    settings_.tangentialModel);
            };
            if (m.rolling) {
                estimateTimeStep ? run(ElasticPlasticRolling{}, std::true_type{})
                                 : run(ElasticPlasticRolling{}, std::false_type{});
            } else {
                estimateTimeStep ? run(NoRolling{}, std::true_type{})
                                 : run(NoRolling{}, std::false_type{});
            }
            if (!estimateTimeStep) return;
            if (parts > 1) {
                m.forChunks(parts, std::uint32_t(parts), [&](std::uint32_t k) {
                    const std::uint32_t end = m.split.grainBegin[k + 1];
                    for (std::uint32_t i = m.split.grainBegin[k]; i < end; ++i)
                        detail::gatherStiffness<D>(m.incidence, m.pairStiffness.data(),
                                                   m.wallStiffness.data(), i, m.sums);
                });
            }
            const double critical = criticalTimeStep<D, Law>(
                p, m.order, walls_, m.sums, table, materials_.size(), settings_.lawOptions);
            if (std::isfinite(critical)) nextDt = settings_.timeStepSafety * critical;
        },
        settings_.contactLaw);
    return nextDt;
}

template <int D>
void Simulation<D>::servoWalls(double dt) {
    // The servo reads the force just measured and sets the speed for this step.
    for (auto& w : walls_) {
        if (w.control != WallControl::Stress) continue;
        const double area = wallArea(int(&w - walls_.data()));
        const double stress = w.normalForce / area;
        const double forceError = (w.servo.goalStress - stress) * area;
        const double previous = w.velocity * w.inward();
        if (w.servo.clipCorrection) {
            const double most = w.servo.maxSpeed * dt;
            const double correction =
                w.contactStiffness > 0.0
                    ? std::clamp(forceError / w.contactStiffness, -most, most)
                    : (forceError > 0.0 ? most : (forceError < 0.0 ? -most : 0.0));
            w.velocity = (w.servo.smoothing * previous +
                          (1.0 - w.servo.smoothing) * w.servo.gain * correction / dt) *
                         w.inward();
            continue;
        }
        double inwardSpeed;
        if (w.contactStiffness > 0.0) {
            const double error = forceError / w.contactStiffness;
            w.servoIntegral += w.servo.integralGain * error;
            w.servoIntegral =
                std::clamp(w.servoIntegral, -w.servo.maxSpeed * dt, w.servo.maxSpeed * dt);
            inwardSpeed = (w.servo.gain * error + w.servoIntegral) / dt;
        } else {
            w.servoIntegral = 0.0;
            inwardSpeed = forceError > 0.0 ? w.servo.maxSpeed : -w.servo.maxSpeed;
        }
        inwardSpeed = w.servo.smoothing * previous + (1.0 - w.servo.smoothing) * inwardSpeed;
        inwardSpeed = std::clamp(inwardSpeed, -w.servo.maxSpeed, w.servo.maxSpeed);
        w.velocity = inwardSpeed * w.inward();
    }
}

namespace {

/// Gathers the contact force and torque of grains [begin, end) (unless the contacts added them
/// already, on one thread) and moves them; returns the largest squared displacement since the
/// Verlet list was built among them (0 if none).
template <int D, class Rolling, bool gather>
double integrateGrains(Particles<D>& p, const std::uint8_t* shared,
                       const detail::Incidence& incidence, const detail::GrainShare<D>* grainShares,
                       const typename Space<D>::Ang* grainRolling,
                       const detail::WallShare<D>* wallShares,
                       const std::vector<typename Space<D>::Vec>& reference,
                       const typename Space<D>::Vec& gravity, double lambda, double kick, double dt,
                       std::size_t begin, std::size_t end) {
    using Vec = typename Space<D>::Vec;
    using Ang = typename Space<D>::Ang;
    double maxDisplacement2 = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
        if constexpr (gather)
            if (shared[i])
                detail::gatherForce<D, Rolling>(incidence, grainShares, grainRolling, wallShares, i,
                                                p.force[i], p.torque[i]);
        Vec f = p.force[i] + p.mass[i] * gravity;
        Ang t = p.torque[i];
        if (lambda > 0.0) {
            for (int a = 0; a < D; ++a)
                f[a] -= lambda * std::abs(f[a]) * sign(f[a] * p.velocity[i][a]);
            if constexpr (D == 2) {
                t -= lambda * std::abs(t) * sign(t * p.angularVelocity[i]);
            } else {
                for (int a = 0; a < 3; ++a)
                    t[a] -= lambda * std::abs(t[a]) * sign(t[a] * p.angularVelocity[i][a]);
            }
        }
        Vec acceleration = f * p.inverseMass[i];
        Ang angularAcceleration = t * p.inverseInertia[i];
        if (const std::uint8_t blocked = p.blocked[i]) {
            for (int a = 0; a < D; ++a)
                if (blocked & (1u << a)) acceleration[a] = 0.0;
            if constexpr (D == 2) {
                if (blocked & dof::rotationZ) angularAcceleration = 0.0;
            } else {
                for (int a = 0; a < 3; ++a)
                    if (blocked & (dof::rotationX << a)) angularAcceleration[a] = 0.0;
            }
        }
        p.velocity[i] += kick * acceleration;
        p.angularVelocity[i] += kick * angularAcceleration;
        p.position[i] += dt * p.velocity[i];
        maxDisplacement2 = std::max(maxDisplacement2, (p.position[i] - reference[i]).squaredNorm());
    }
    return maxDisplacement2;
}

}  // namespace

namespace {

template <int D>
void moveWalls(std::vector<Wall<D>>& walls, double dt) {
    for (auto& w : walls)
        w.position += dt * w.velocity;
}

}  // namespace

template <int D>
void Simulation<D>::integrate(double dt) {
    Impl& m = *impl_;
    auto& p = particles_;
    // Velocities live at half steps: with a varying step the kick spans half of each neighbour.
    const double kick = previousDt_ > 0.0 ? 0.5 * (previousDt_ + dt) : dt;
    previousDt_ = dt;
    const Vec gravity = settings_.gravity;
    const double lambda = settings_.cundallDamping;
    const auto& reference = m.verlet.referencePositions();
    const int parts = m.stepThreads;
    if (parts == 1) {
        m.maxDisplacement2 =
            std::max(m.maxDisplacement2, integrateGrains<D, NoRolling, false>(
                                             p, nullptr, m.incidence, nullptr, nullptr, nullptr,
                                             reference, gravity, lambda, kick, dt, 0, p.size()));
    } else {
        m.chunkMaxDisplacement2.assign(std::size_t(parts), 0.0);
        const std::uint8_t* shared = m.split.shared.data();
        m.forChunks(parts, std::uint32_t(parts), [&](std::uint32_t k) {
            const auto start = std::chrono::steady_clock::now();
            const std::size_t begin = m.split.integrateBegin[k],
                              end = m.split.integrateBegin[k + 1];
            m.chunkMaxDisplacement2[k] =
                m.rolling
                    ? integrateGrains<D, ElasticPlasticRolling, true>(
                          p, shared, m.incidence, m.grainShares.data(), m.grainRolling.data(),
                          m.wallShares.data(), reference, gravity, lambda, kick, dt, begin, end)
                    : integrateGrains<D, NoRolling, true>(
                          p, shared, m.incidence, m.grainShares.data(), m.grainRolling.data(),
                          m.wallShares.data(), reference, gravity, lambda, kick, dt, begin, end);
            // The walls' sums, in the same pass (nothing in it reads them): each part its own
            // walls, each wall's in list order, as on one thread.
            detail::gatherWalls<D>(walls_, m.split, m.wallShares.data(), int(k));
            m.integrateSeconds[k] +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        });
        // The servo on the walls and their motion (a few walls: not worth a pass).
        servoWalls(dt);
        moveWalls(walls_, dt);
        // A maximum is exact: the same whichever way the grains were split.
        for (const double chunk : m.chunkMaxDisplacement2)
            m.maxDisplacement2 = std::max(m.maxDisplacement2, chunk);
        if (++m.stepsTimed == Impl::rebalanceEvery) {
            m.split.rebalance(m.contactSeconds, m.integrateSeconds, m.pairs, m.wallPairs);
            std::fill(m.contactSeconds.begin(), m.contactSeconds.end(), 0.0);
            std::fill(m.integrateSeconds.begin(), m.integrateSeconds.end(), 0.0);
            m.stepsTimed = 0;
        }
        return;
    }
    moveWalls(walls_, dt);
}

namespace {

template <int D>
std::optional<Finding> healthFinding(const Particles<D>& p, const std::vector<Wall<D>>& walls,
                                     const std::vector<ContactState<D>>& pairs,
                                     const std::vector<ContactState<D>>& wallPairs,
                                     double overlapLimit, std::int64_t step, double time) {
    std::optional<Finding> finding = nonFiniteParticle(p, step);
    if (!finding) finding = escapedParticle(p, walls, step, time);
    if (!finding) finding = excessiveOverlap(p, pairs, wallPairs, overlapLimit, step);
    return finding;
}

}  // namespace

template <int D>
void Simulation<D>::checkHealth() {
    const double limit = settings_.overlapLimit;
    // Looked for in the engine's order; what is found is named from the state in id order, where
    // the first finding (and every index in its message) is the one of a run never re-ordered.
    if (!healthFinding(particles_, walls_, impl_->pairs, impl_->wallPairs, limit, steps_, time_))
        return;
    const auto finding =
        healthFinding(particles(), walls_, pairContacts(), wallContacts(), limit, steps_, time_);
    fail(finding->kind, finding->message);
}

template <int D>
void Simulation<D>::step() {
    if (failure_) return;
    changed();
    if (!impl_->tablesValid) prepareContactTables();
    if (skin_ <= 0.0) {
        skin_ = settings_.verletSkin > 0.0 ? settings_.verletSkin
                                           : 0.15 * (particles_.size() ? meanRadius() : 1.0);
    }
    const double dt = timeStep();
    refreshNeighbours();
    const bool estimateTimeStep =
        settings_.fixedTimeStep <= 0.0 && steps_ % settings_.timeStepInterval == 0;
    impl_->stepThreads =
        settings_.threads > 1 && impl_->splitChoice.next(settings_.threads) ? settings_.threads : 1;
    prepareContactPass(estimateTimeStep);
    const double nextDt = contactForces(dt, estimateTimeStep);
    // On threads, integrate() gathers the walls' sums in its pass, then runs the servo.
    if (impl_->stepThreads == 1) servoWalls(dt);
    integrate(dt);
    time_ += dt;
    ++steps_;
    dt_ = nextDt;
    if (steps_ % settings_.checkInterval == 0) checkHealth();
}

template <int D>
bool Simulation<D>::run(std::int64_t count) {
    for (std::int64_t s = 0; s < count && !failure_; ++s)
        step();
    return !failure_;
}

}  // namespace graincal

#include "diagnostics.ipp"

namespace graincal {

template class Simulation<2>;
template class Simulation<3>;
template struct SimulationSettings<2>;
template struct SimulationSettings<3>;

}  // namespace graincal
