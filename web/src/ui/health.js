// The header's health line (GET /api/health). While the store cannot write, the line says so in
// words a user can act on, from the health's database code, not from SQLite's sentence: a full
// disk keeps finished runs but takes nothing new, a held lock delays, a damaged file needs an
// operator.

const databaseWarnings = {
  full: "the database's disk is full: new work is refused; finished runs are kept and recorded once there is room",
  busy: "the database is locked by another program: submissions wait or are refused for a moment",
  read_only: "the database refuses writes: new work is refused",
  io_error: "the database's disk reported an error: new work may be refused",
  corrupt: "the database is damaged: ask the operator to run graincal store check",
};

export function describeHealth(health) {
  const summary =
    `engine ${health.engine_version} · ${health.running} running · ` +
    `${health.queue_length} queued · ${health.workers} workers · database ${health.database}`;
  const warnings = [];
  if (databaseWarnings[health.database]) warnings.push(databaseWarnings[health.database]);
  if (health.unrecorded_runs > 0)
    warnings.push(`${health.unrecorded_runs} finished runs wait to be recorded`);
  return {
    text: warnings.length ? `${summary} — ${warnings.join("; ")}` : summary,
    status: health.status,
  };
}
