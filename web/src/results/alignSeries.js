// Line charts here share one x axis per plot, but each series has its own x values (one curve
// per confining stress, a model on its own grid). This merges them onto the union of their x
// values, with null where a series has no point; the chart then spans the gaps.

/**
 * @param {{x: number[], y: number[]}[]} series
 * @returns {{x: number[], ys: (number|null)[][]}}
 */
export function alignSeries(series) {
  const xs = new Set();
  for (const { x, y } of series)
    x.forEach((value, k) => {
      if (Number.isFinite(value) && Number.isFinite(y[k])) xs.add(value);
    });
  const x = [...xs].sort((p, q) => p - q);
  const column = new Map(x.map((value, k) => [value, k]));
  const ys = series.map((one) => {
    const aligned = new Array(x.length).fill(null);
    one.x.forEach((value, k) => {
      if (Number.isFinite(value) && Number.isFinite(one.y[k]))
        aligned[column.get(value)] = one.y[k];
    });
    return aligned;
  });
  return { x, ys };
}
