// A biaxial or triaxial result → the series of its plots: q–ε1 and εv–ε1, one measured line
// per confining stress with its fitted model drawn over it. Strains are plotted in %.

import { deviatorModel, strainGrid, volumetricModel } from "./curveModels.js";

const PERCENT = 100;
const MODEL_INTERVALS = 120;

const toPercent = (values) => values.map((value) => value * PERCENT);

function stageName(stage) {
  return `σ₃ = ${stage.confining_kPa} kPa`;
}

function modelSeries(model, maxStrain, stageIndex, name, scaleY) {
  if (!model || !(maxStrain > 0)) return [];
  const strains = strainGrid(maxStrain, MODEL_INTERVALS);
  return [
    {
      label: `${name} (fit)`,
      role: "model",
      stage: stageIndex,
      x: toPercent(strains),
      y: strains.map((strain) => model(strain) * scaleY),
    },
  ];
}

const hasCurve = (stage) => stage?.curve?.axial_strain?.length > 0;

/**
 * @returns {{deviator: Series[], volumetric: Series[]}} with Series = {label, role: "data"|"model",
 *   stage: index of the stage in result.stages (it picks the colour), x: ε1 in %, y: q in kPa or εv in %}
 */
export function shearPlotSeries(result) {
  const deviator = [];
  const volumetric = [];
  (result?.stages ?? []).forEach((stage, index) => {
    if (!hasCurve(stage)) return;
    const { curve } = stage;
    const name = stageName(stage);
    const axial = toPercent(curve.axial_strain);
    const maxStrain = Math.max(...curve.axial_strain.filter(Number.isFinite));
    deviator.push({ label: name, role: "data", stage: index, x: axial, y: curve.q_kPa });
    deviator.push(...modelSeries(deviatorModel(stage.fits?.deviator), maxStrain, index, name, 1));
    if (curve.volumetric_strain) {
      volumetric.push({
        label: name,
        role: "data",
        stage: index,
        x: axial,
        y: toPercent(curve.volumetric_strain),
      });
    }
    volumetric.push(
      ...modelSeries(volumetricModel(stage.fits?.volumetric), maxStrain, index, name, PERCENT),
    );
  });
  return { deviator, volumetric };
}
