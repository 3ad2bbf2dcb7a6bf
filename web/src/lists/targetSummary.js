// A calibration request in one line: "φ_peak 32 ± 1°, E50 20 MPa ± 10 %, ν 0.3 ± 0.05 at
// σ_c = 100 kPa (biaxial)".

import { formatCompact } from "../ui/format.js";

const MODULUS_NAMES = { E50: "E50", initial: "E_initial", E_ur: "E_ur" };

/** E's name under the request's definition: "E50", "E_initial", "E_ur". */
export const modulusName = (request) =>
  MODULUS_NAMES[request?.targets?.E_definition ?? "E50"] ?? request.targets.E_definition;

export function summariseTargets(request) {
  const t = request?.targets ?? {};
  const tol = request?.tolerances ?? {};
  const parts = [];
  if (Number.isFinite(t.friction_deg))
    parts.push(
      `φ_peak ${formatCompact(t.friction_deg)} ± ${formatCompact(tol.friction_deg ?? 1)}°`,
    );
  if (Number.isFinite(t.residual_friction_deg))
    parts.push(
      `φ_res ${formatCompact(t.residual_friction_deg)} ± ${formatCompact(tol.friction_deg ?? 1)}°`,
    );
  if (Number.isFinite(t.E_MPa)) {
    const name = modulusName(request);
    parts.push(
      `${name} ${formatCompact(t.E_MPa)} MPa ± ${formatCompact(100 * (tol.E_relative ?? 0.1))} %`,
    );
  }
  if (Number.isFinite(t.poisson))
    parts.push(`ν ${formatCompact(t.poisson)} ± ${formatCompact(tol.poisson ?? 0.05)}`);
  if (Number.isFinite(t.psi_deg))
    parts.push(`ψ ${formatCompact(t.psi_deg)} ± ${formatCompact(tol.psi_deg ?? 2)}°`);
  if (Number.isFinite(t.m)) {
    const second = t.second_confining_kPa ?? 4 * (t.reference_confining_kPa ?? 100);
    parts.push(
      `m ${formatCompact(t.m)} ± ${formatCompact(tol.m ?? 0.05)} (σ₂ ${formatCompact(second)} kPa)`,
    );
  }
  if (Number.isFinite(t.E_oed_MPa))
    parts.push(
      `E_oed ${formatCompact(t.E_oed_MPa)} MPa ± ${formatCompact(100 * (tol.E_oed_relative ?? 0.1))} %`,
    );
  const stress = t.reference_confining_kPa ?? 100;
  return `${parts.join(", ")} at σ_c = ${formatCompact(stress)} kPa (${request?.test ?? "biaxial"})`;
}
