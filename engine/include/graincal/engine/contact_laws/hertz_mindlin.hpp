#pragma once
// Hertz–Mindlin with viscous damping from restitution (the default law; LIGGGHTS'
// hertz/mindlin, Yade's Law2_ScGeom_MindlinPhys_Mindlin with en/es).
//
//   1/E* = (1−ν1²)/E1 + (1−ν2²)/E2,   1/G* = 2(2−ν1)(1+ν1)/E1 + 2(2−ν2)(1+ν2)/E2
//   S_n = 2E*√(R*δ),  F_n = 4/3 E*√R* δ^{3/2} − 2√(5/6) β_n √(S_n m*) v_n
//   S_t = 8G*√(R*δ),  F_t = −S_t ξ − 2√(5/6) β_t √(S_t m*) v_t,   |F_t| ≤ μ F_n,elastic
// with β = ln e / √(ln² e + π²), v_n the approach rate and ξ the accumulated tangential
// displacement (Tsuji et al. 1992; Di Renzo & Di Maio 2004; Thornton et al. 2013). The tangential
// spring and slider are one of the variants of tangential_slider.hpp; β_t is from e_t, or from
// e_n as LIGGGHTS has it, or γ_t = γ_n (LawOptions::tangentialDamping).

#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/engine/material.hpp"

#include <cmath>

namespace graincal {

struct HertzMindlin {
    static constexpr const char* name = "hertz_mindlin";

    struct Parameters {
        double effectiveYoung;  ///< E*
        double effectiveShear;  ///< G*
        double friction;        ///< μ = tan φ of the weaker material
        double normalDamping;   ///< −2√(5/6) β_n ≥ 0
        double tangentialDamping;  ///< −2√(5/6) β_t √(S_t/S_n) ≥ 0, so γ_t = this · √(S_n m*)
        bool clipAttractive;
    };

    static Parameters combine(const Material& a, const Material& b, const LawOptions& options);

    static ContactResponse evaluate(const Parameters& p, const ContactGeometry& g) {
        const double contactRadius = std::sqrt(g.effectiveRadius * g.overlap);
        const double normalStiffness = 2.0 * p.effectiveYoung * contactRadius;
        const double tangentialStiffness = 8.0 * p.effectiveShear * contactRadius;
        const double root = std::sqrt(normalStiffness * g.effectiveMass);
        const double elastic = (2.0 / 3.0) * normalStiffness * g.overlap;
        double normalForce = elastic + p.normalDamping * root * g.approachRate;
        if (p.clipAttractive && normalForce < 0.0) normalForce = 0.0;
        return {normalForce, elastic, normalStiffness, tangentialStiffness,
                p.tangentialDamping * root};
    }

    /// ∫F dδ of the Hertz spring: 8/15 E* √R* δ^{5/2}.
    static double elasticEnergy(const Parameters& p, const ContactGeometry& g) {
        return (8.0 / 15.0) * p.effectiveYoung * std::sqrt(g.effectiveRadius) *
               std::pow(g.overlap, 2.5);
    }
};

}  // namespace graincal
