// What an oedometer result reports: compression indices from the void ratio and, reliable even
// when the grains are too soft, from the strain; the preconsolidation stress (Pacheco Silva);
// Janbu's law for the oedometric modulus E_oed = p_a K (σ/p_a)^n.

export function oedometerParameterRows(result) {
  const janbu = result?.janbu ?? {};
  const rows = [
    {
      key: "kappa",
      label: "Recompression index κ (from e, per log₁₀ σ)",
      unit: "–",
      value: result?.kappa,
      digits: 3,
    },
    {
      key: "lambda",
      label: "Compression index λ (from e, per log₁₀ σ)",
      unit: "–",
      value: result?.lambda,
      digits: 3,
    },
    {
      key: "kappa_strain",
      label: "Recompression index κε (from ε)",
      unit: "–",
      value: result?.kappa_strain,
      digits: 3,
    },
    {
      key: "lambda_strain",
      label: "Compression index λε (from ε)",
      unit: "–",
      value: result?.lambda_strain,
      digits: 3,
    },
    {
      key: "preconsolidation_kPa",
      label: "Preconsolidation stress σₚ (from e)",
      unit: "kPa",
      value: result?.preconsolidation_kPa,
      digits: 4,
    },
    {
      key: "preconsolidation_from_strain_kPa",
      label: "Preconsolidation stress σₚ (from ε)",
      unit: "kPa",
      value: result?.preconsolidation_from_strain_kPa,
      digits: 4,
    },
    { key: "janbu_K", label: "Janbu modulus number K", unit: "–", value: janbu.K, digits: 4 },
    { key: "janbu_n", label: "Janbu exponent n", unit: "–", value: janbu.n, decimals: 3 },
    { key: "janbu_r2", label: "R² of Janbu's law", unit: "–", value: janbu.r2, decimals: 3 },
  ];
  // Only a test with an unload–reload loop has an unloading slope.
  if (result?.kappa_unload !== undefined) {
    rows.splice(2, 0, {
      key: "kappa_unload",
      label: "Unloading index κᵤ (from e, per log₁₀ σ)",
      unit: "–",
      value: result.kappa_unload,
      digits: 3,
    });
  }
  return rows;
}

/** E_oed against σ (MPa, kPa) as measured and as Janbu's law gives it, for a plot. */
export function oedometricModulusSeries(result) {
  const points = (result?.E_oed ?? []).filter(
    (p) => p.stress_kPa > 0 && Number.isFinite(p.E_oed_MPa),
  );
  if (points.length === 0) return [];
  const series = [
    {
      label: "E_oed measured",
      role: "data",
      stage: 0,
      x: points.map((p) => p.stress_kPa),
      y: points.map((p) => p.E_oed_MPa),
    },
  ];
  const { K, n, p_a_kPa: atmosphere = 101.325 } = result.janbu ?? {};
  if (Number.isFinite(K) && Number.isFinite(n)) {
    const x = points.map((p) => p.stress_kPa);
    const y = x.map((stress) => (atmosphere * K * (stress / atmosphere) ** n) / 1000);
    series.push({ label: "Janbu's law", role: "model", stage: 0, x, y });
  }
  return series;
}
