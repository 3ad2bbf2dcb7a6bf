#pragma once
// Linear spring–dashpot with a Coulomb slider (Cundall & Strack 1979), stiffnesses as in Yade's
// Ip2_FrictMat_FrictMat_FrictPhys: each particle is a spring k = 2rE (normal) and 2rEν
// (tangential), the contact is the two in series, k = k1k2/(k1+k2). A wall contributes a spring
// of its own modulus at the sphere's radius. Damping from restitution, exact for a linear spring:
//   γ = −2β √(k m*),  β = ln e / √(ln² e + π²).

#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/engine/material.hpp"

#include <cmath>

namespace graincal {

struct LinearSpringDashpot {
    static constexpr const char* name = "linear_spring_dashpot";

    struct Parameters {
        double young1, young2;  ///< E of each side
        double poisson1, poisson2;
        double friction;
        double normalDamping;        ///< −2β_n
        double tangentialDamping;    ///< −2β_t (or −2β_n, see TangentialDamping)
        bool dampTangentLikeNormal;  ///< γ_t = γ_n (TangentialDamping::NormalDashpot)
        bool clipAttractive;
    };

    static Parameters combine(const Material& a, const Material& b, const LawOptions& options);

    static double series(double k1, double k2) { return k1 + k2 > 0 ? k1 * k2 / (k1 + k2) : 0.0; }

    static ContactResponse evaluate(const Parameters& p, const ContactGeometry& g) {
        const double kn = series(2.0 * g.radius1 * p.young1, 2.0 * g.radius2 * p.young2);
        const double kt = series(2.0 * g.radius1 * p.young1 * p.poisson1,
                                 2.0 * g.radius2 * p.young2 * p.poisson2);
        const double elastic = kn * g.overlap;
        double normalForce =
            elastic + p.normalDamping * std::sqrt(kn * g.effectiveMass) * g.approachRate;
        if (p.clipAttractive && normalForce < 0.0) normalForce = 0.0;
        return {
            normalForce, elastic, kn, kt,
            p.tangentialDamping * std::sqrt((p.dampTangentLikeNormal ? kn : kt) * g.effectiveMass)};
    }

    static double elasticEnergy(const Parameters& p, const ContactGeometry& g) {
        const double kn = series(2.0 * g.radius1 * p.young1, 2.0 * g.radius2 * p.young2);
        return 0.5 * kn * g.overlap * g.overlap;
    }
};

}  // namespace graincal
