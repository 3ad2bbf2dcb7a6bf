// An oedometer result → the series of its ε–log σ and e–log σ plots. An unload–reload loop
// makes σ go down and up again, so the stages are split into runs of one direction (a
// plotted line needs increasing x; a run going down is drawn reversed, which looks the same).
// Stages whose grains are too soft for the stress are marked on both plots.

const PERCENT = 100;

/** Index ranges [start, end] (inclusive) over which xs only rises or only falls. */
export function monotonicRuns(xs) {
  const runs = [];
  let start = 0;
  let direction = 0;
  for (let k = 1; k < xs.length; k += 1) {
    const step = Math.sign(xs[k] - xs[k - 1]);
    if (step === 0) continue;
    if (direction !== 0 && step !== direction) {
      runs.push({ start, end: k - 1, direction });
      start = k - 1;
    }
    direction = step;
  }
  if (xs.length > 0) runs.push({ start, end: xs.length - 1, direction: direction || 1 });
  return runs;
}

function branchNames(runs) {
  let unloaded = false;
  return runs.map(({ direction }) => {
    if (direction < 0) {
      unloaded = true;
      return "unloading";
    }
    return unloaded ? "reloading" : "loading";
  });
}

function curveSeries(stages, valueOf, markerLabel) {
  const stress = stages.map((stage) => stage.stress_kPa);
  const runs = monotonicRuns(stress);
  const names = branchNames(runs);
  const series = runs.map(({ start, end, direction }, k) => {
    const x = stress.slice(start, end + 1);
    const y = stages.slice(start, end + 1).map(valueOf);
    if (direction < 0) {
      x.reverse();
      y.reverse();
    }
    return { label: names[k], role: "data", stage: k, x, y };
  });
  const soft = stages.filter((stage) => stage.soft_grains);
  if (soft.length > 0) {
    series.push({
      label: markerLabel,
      role: "marker",
      x: soft.map((stage) => stage.stress_kPa),
      y: soft.map(valueOf),
    });
  }
  return series;
}

/** @returns {{strain: Series[], voidRatio: Series[]}}, x: σv in kPa, y: ε in % or e */
export function oedometerPlotSeries(result) {
  const stages = (result?.stages ?? []).filter((stage) => stage.stress_kPa > 0);
  const marker = "grains too soft";
  return {
    strain: curveSeries(stages, (stage) => stage.strain * PERCENT, marker),
    voidRatio: curveSeries(stages, (stage) => stage.void_ratio, marker),
  };
}
