// Diagnostics of a Simulation: included by simulation.cpp, so that Simulation<D> is explicitly
// instantiated in one translation unit. The sums run over the state in id order (particles(),
// pairContacts(), wallContacts()): the order of a run whose grains were never re-ordered.

#include <limits>

namespace graincal {

template <int D>
double Simulation<D>::thickness() const {
    if constexpr (D == 3) {
        return 1.0;
    } else {
        return settings_.thickness > 0.0 ? settings_.thickness : 1.01 * 2.0 * maxRadius_;
    }
}

template <int D>
double Simulation<D>::maxRadius() const {
    return maxRadius_;
}

template <int D>
double Simulation<D>::meanRadius() const {
    if (particles_.size() == 0) return 0.0;
    double sum = 0.0;
    for (const double r : particles().radius)
        sum += r;
    return sum / double(particles_.size());
}

template <int D>
double Simulation<D>::extent(int axis) const {
    const Wall<D>* lower = nullptr;
    const Wall<D>* upper = nullptr;
    for (const auto& w : walls_) {
        if (w.axis != axis) continue;
        (w.side == WallSide::Lower ? lower : upper) = &w;
    }
    if (lower && upper) return upper->position - lower->position;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        lo = std::min(lo, particles_.position[i][axis] - particles_.radius[i]);
        hi = std::max(hi, particles_.position[i][axis] + particles_.radius[i]);
    }
    if (lower) lo = lower->position;
    if (upper) hi = upper->position;
    return hi > lo ? hi - lo : 0.0;
}

template <int D>
double Simulation<D>::wallArea(int wall) const {
    double area = thickness();
    for (int a = 0; a < D; ++a)
        if (a != walls_.at(wall).axis) area *= extent(a);
    return area;
}

template <int D>
double Simulation<D>::wallStress(int wall) const {
    return walls_.at(wall).normalForce / wallArea(wall);
}

template <int D>
double Simulation<D>::boxVolume() const {
    double volume = thickness();
    for (int a = 0; a < D; ++a)
        volume *= extent(a);
    return volume;
}

template <int D>
double Simulation<D>::porosity() const {
    double solid = 0.0, box = 1.0;
    for (const double r : particles().radius)
        solid += D == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
    for (int a = 0; a < D; ++a)
        box *= extent(a);
    return box > 0.0 ? 1.0 - solid / box : 0.0;
}

template <int D>
typename Simulation<D>::Tensor Simulation<D>::averageStress() const {
    Tensor sum = Tensor::Zero();
    const auto& p = particles();
    for (const auto& c : pairContacts()) {
        if (!c.touching()) continue;
        sum += (p.position[c.second] - p.position[c.first]) * c.force.transpose();
    }
    for (const auto& c : wallContacts()) {
        if (!c.touching()) continue;
        Vec n = Vec::Zero();
        n[walls_[c.second].axis] = -walls_[c.second].inward();
        sum += (p.radius[c.first] - 0.5 * c.overlap) * n * c.force.transpose();
    }
    const double volume = boxVolume();
    return volume > 0.0 ? Tensor(sum / volume) : Tensor::Zero();
}

template <int D>
double Simulation<D>::kineticEnergy() const {
    const auto& p = particles();
    double energy = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
                  0.5 * p.inertia(i) * Space<D>::dot(p.angularVelocity[i], p.angularVelocity[i]);
    return energy;
}

template <int D>
double Simulation<D>::gravitationalEnergy() const {
    const auto& p = particles();
    double energy = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        energy -= p.mass[i] * settings_.gravity.dot(p.position[i]);
    return energy;
}

template <int D>
double Simulation<D>::elasticEnergy() const {
    const auto& p = particles();
    double energy = 0.0;
    std::visit(
        [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            // Once per material pair, as the force loop does (a profile's combine may solve for
            // its damping), not once per contact.
            const auto table = lawTable<D, Law>(materials_, settings_.lawOptions);
            const std::size_t materials = materials_.size();
            for (const auto& c : pairContacts()) {
                if (!c.touching()) continue;
                const std::size_t i = c.first, j = c.second;
                const double ri = p.radius[i], rj = p.radius[j];
                const ContactGeometry g{c.overlap,
                                        0.0,
                                        ri,
                                        rj,
                                        ri * rj / (ri + rj),
                                        p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])};
                energy += Law::elasticEnergy(
                    table[std::size_t(p.material[i]) * materials + std::size_t(p.material[j])], g);
            }
            for (const auto& c : wallContacts()) {
                if (!c.touching()) continue;
                const std::size_t i = c.first;
                const double r = p.radius[i];
                const ContactGeometry g{
                    c.overlap, 0.0, r, r, settings_.lawOptions.wallEffectiveRadius(r), p.mass[i]};
                energy += Law::elasticEnergy(table[std::size_t(p.material[i]) * materials +
                                                   std::size_t(walls_[c.second].material)],
                                             g);
            }
        },
        settings_.contactLaw);
    return energy;
}

template <int D>
StateSummary Simulation<D>::summary() const {
    const auto& p = particles();
    const std::size_t n = p.size();
    StateSummary s;
    std::vector<std::uint32_t> contactsOf(n, 0);
    double forceSum = 0.0, overlapSum = 0.0, pairForceSum = 0.0;
    for (const auto& c : pairContacts()) {
        if (!c.touching()) continue;
        ++contactsOf[c.first];
        ++contactsOf[c.second];
        ++s.particleContacts;
        const double f = c.force.norm();
        forceSum += f;
        pairForceSum += f;
        overlapSum += c.overlap;
        s.maxOverlapRatio = std::max(s.maxOverlapRatio,
                                     c.overlap / std::min(p.radius[c.first], p.radius[c.second]));
    }
    for (const auto& c : wallContacts()) {
        if (!c.touching()) continue;
        ++contactsOf[c.first];
        ++s.wallContacts;
        forceSum += c.force.norm();
        s.maxOverlapRatio = std::max(s.maxOverlapRatio, c.overlap / p.radius[c.first]);
    }
    const std::size_t contacts = s.particleContacts + s.wallContacts;
    if (s.particleContacts > 0) {
        s.meanContactForce = pairForceSum / double(s.particleContacts);
        s.meanOverlap = overlapSum / double(s.particleContacts);
    }
    double resultantSum = 0.0;
    std::size_t free = 0;
    constexpr std::uint8_t translations = (1u << D) - 1;
    for (std::size_t i = 0; i < n; ++i) {
        if ((p.blocked[i] & translations) == translations) continue;
        resultantSum += (p.force[i] + p.mass[i] * settings_.gravity).norm();
        ++free;
    }
    if (contacts > 0 && free > 0)
        s.unbalancedForce = (resultantSum / double(free)) / (forceSum / double(contacts));
    else
        s.unbalancedForce = std::numeric_limits<double>::infinity();
    std::size_t total = 0, mechanical = 0, mechanicalParticles = 0;
    for (std::size_t i = 0; i < n; ++i) {
        total += contactsOf[i];
        if (contactsOf[i] >= 2) {
            mechanical += contactsOf[i];
            ++mechanicalParticles;
        }
    }
    if (n > 0) s.coordinationNumber = double(total) / double(n);
    if (mechanicalParticles > 0)
        s.mechanicalCoordinationNumber = double(mechanical) / double(mechanicalParticles);
    s.kineticEnergy = kineticEnergy();
    return s;
}

}  // namespace graincal
