// One line that tells runs apart in the list: the grains, the sample and the loading.

const list = (values) => (Array.isArray(values) ? values.join(", ") : String(values));

export function summariseSpec(spec) {
  if (!spec || typeof spec !== "object") return "";
  const parts = [];
  const material = spec.material ?? {};
  if (material.friction_deg !== undefined) parts.push(`φμ ${material.friction_deg}°`);
  if (material.E_MPa !== undefined) parts.push(`Eₚ ${material.E_MPa} MPa`);
  if (material.rolling_resistance) parts.push(`μᵣ ${material.rolling_resistance}`);
  const sample = spec.sample ?? {};
  if (sample.width_mm !== undefined && sample.height_mm !== undefined) {
    const depth =
      sample.depth_mm !== undefined && sample.depth_mm !== null ? ` × ${sample.depth_mm}` : "";
    parts.push(`${sample.width_mm} × ${sample.height_mm}${depth} mm`);
  }
  if (sample.porosity !== undefined && sample.porosity !== null) parts.push(`n ${sample.porosity}`);
  else if (sample.relative_density !== undefined && sample.relative_density !== null)
    parts.push(`D_r ${sample.relative_density}`);
  if (spec.confining_kPa !== undefined) parts.push(`σ₃ ${list(spec.confining_kPa)} kPa`);
  if (Array.isArray(spec.stages_kPa) && spec.stages_kPa.length > 0) {
    const stages = spec.stages_kPa;
    parts.push(`σᵥ ${stages[0]}–${stages[stages.length - 1]} kPa (${stages.length} stages)`);
  }
  return parts.join(", ");
}
