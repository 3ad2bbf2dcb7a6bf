// Real results of graincal runs: a biaxial test at two confining stresses and an oedometer
// test whose grains get too soft at high stress.
import { readFileSync } from "node:fs";

const load = (name) =>
  JSON.parse(readFileSync(new URL(`./fixtures/${name}`, import.meta.url), "utf8"));

export const biaxialResult = load("biaxial_result.json");
export const oedometerResult = load("oedometer_result.json");
