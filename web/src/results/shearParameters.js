// What a laboratory reports from a set of biaxial or triaxial tests, read off the result: one
// column per confining stress, the envelope over all of them, and Janbu's law for the modulus.
// Each row: key (stable, for tests and CSS), label, unit, value(stage), decimals or digits.

export function shearParameterRows(test) {
  const planeStrain = test !== "triaxial";
  return [
    {
      key: "confining_kPa",
      label: "Confining stress σ₃",
      unit: "kPa",
      value: (s) => s.confining_kPa,
      digits: 4,
    },
    {
      key: "peak_q_kPa",
      label: "Peak deviator q",
      unit: "kPa",
      value: (s) => s.peak?.q_kPa,
      digits: 4,
    },
    {
      key: "peak_axial_strain",
      label: "Axial strain at peak ε₁",
      unit: "%",
      value: (s) => s.peak?.axial_strain * 100,
      decimals: 2,
    },
    {
      key: "peak_friction_deg",
      label: "Peak friction angle φₚ",
      unit: "°",
      value: (s) => s.peak?.friction_angle_deg,
      decimals: 1,
    },
    {
      key: "residual_friction_deg",
      label: "Residual friction angle φᵣ",
      unit: "°",
      value: (s) => s.residual?.friction_angle_deg,
      decimals: 1,
    },
    {
      key: "E_initial_MPa",
      label: planeStrain
        ? "Initial modulus Eᵢ = dq/dε₁ (plane strain: E/(1−ν²))"
        : "Initial modulus Eᵢ = dq/dε₁",
      unit: "MPa",
      value: (s) => s.E_initial_MPa,
      digits: 3,
    },
    {
      key: "E50_MPa",
      label: "Secant modulus E₅₀",
      unit: "MPa",
      value: (s) => s.E50_MPa,
      digits: 3,
    },
    {
      key: "young_modulus_MPa",
      label: "Young's modulus E of the soil",
      unit: "MPa",
      value: (s) => s.elasticity?.young_modulus_MPa,
      digits: 3,
    },
    {
      key: "poisson_ratio",
      label: "Poisson's ratio ν",
      unit: "–",
      value: (s) => s.poisson_ratio,
      decimals: 3,
    },
    {
      key: "dilatancy_angle_deg",
      label: "Dilatancy angle ψ",
      unit: "°",
      value: (s) => s.dilatancy_angle_deg,
      decimals: 1,
    },
    {
      key: "deviator_r2",
      label: "R² of the deviator fit",
      unit: "–",
      value: (s) => s.fits?.deviator?.r2,
      decimals: 3,
    },
    {
      key: "volumetric_r2",
      label: "R² of the volumetric fit",
      unit: "–",
      value: (s) => s.fits?.volumetric?.r2,
      decimals: 3,
    },
    {
      key: "max_inertial_number",
      label: "Max inertial number I",
      unit: "–",
      value: (s) => s.max_inertial_number,
      digits: 2,
    },
  ];
}

/** The Mohr–Coulomb envelopes as rows: {name, friction_deg, cohesion_kPa, r2, tests, note}. */
export function envelopeRows(result) {
  return ["peak", "residual"]
    .map((name) => ({ name, envelope: result?.envelope?.[name] }))
    .filter(({ envelope }) => envelope)
    .map(({ name, envelope }) => ({
      name,
      friction_deg: envelope.friction_angle_deg,
      cohesion_kPa: envelope.cohesion_kPa,
      r2: envelope.r2 ?? envelope.quality?.r2,
      tests: envelope.tests,
      note: [
        envelope.from_single_test ? "from a single test" : null,
        envelope.cohesion_assumed_zero ? "cohesion taken as zero" : null,
        envelope.quality && envelope.quality.ok === false ? "poor fit" : null,
      ]
        .filter(Boolean)
        .join("; "),
    }));
}
