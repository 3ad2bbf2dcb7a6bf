// api/ owns talking to the server: one function per endpoint of contract/openapi.json, the
// token, ApiError. It imports nothing of the page; every page and form may import it.
//
// The graincal HTTP API (contract/openapi.json), same origin as the page. Every error
// answer is {error, field?}; it comes back as an ApiError carrying both.

const TOKEN_KEY = "graincal.token";

export class ApiError extends Error {
  constructor(status, message, field) {
    super(message);
    this.name = "ApiError";
    this.status = status;
    this.field = field ?? null;
  }
}

function authorization() {
  const token = globalThis.localStorage?.getItem(TOKEN_KEY);
  return token ? { Authorization: `Bearer ${token}` } : {};
}

async function readJson(response) {
  const text = await response.text();
  if (!text) return null;
  try {
    return JSON.parse(text);
  } catch {
    return { error: text };
  }
}

async function request(method, path, body, { retryWithToken = true } = {}) {
  const headers = { Accept: "application/json", ...authorization() };
  if (body !== undefined) headers["Content-Type"] = "application/json";
  let response;
  try {
    response = await fetch(path, {
      method,
      headers,
      body: body === undefined ? undefined : JSON.stringify(body),
    });
  } catch (error) {
    throw new ApiError(0, `the server cannot be reached (${error.message})`);
  }
  const payload = await readJson(response);
  // A server started with --token guards POST and DELETE; ask once, keep it for the session.
  if (response.status === 401 && retryWithToken && globalThis.prompt) {
    const token = globalThis.prompt("This graincal server needs its access token:");
    if (token) {
      globalThis.localStorage?.setItem(TOKEN_KEY, token.trim());
      return request(method, path, body, { retryWithToken: false });
    }
  }
  if (!response.ok) {
    throw new ApiError(
      response.status,
      payload?.error ?? `${response.status} ${response.statusText}`,
      payload?.field,
    );
  }
  return { status: response.status, body: payload };
}

/** 202 {id, status} when queued or joined; 200 with the finished run when it was cached. */
export const submitRun = (spec) => request("POST", "/api/runs", spec);

export const getRun = async (id) => (await request("GET", `/api/runs/${id}`)).body;

export async function listRuns({ status, kind, limit = 50, offset = 0 } = {}) {
  const query = new URLSearchParams();
  if (status) query.set("status", status);
  if (kind) query.set("kind", kind);
  query.set("limit", String(limit));
  query.set("offset", String(offset));
  return (await request("GET", `/api/runs?${query}`)).body;
}

export const cancelRun = (id) => request("DELETE", `/api/runs/${id}`);

export const getHealth = async () => (await request("GET", "/api/health")).body;

function pageQuery({ status, limit = 50, offset = 0 } = {}) {
  const query = new URLSearchParams();
  if (status) query.set("status", status);
  query.set("limit", String(limit));
  query.set("offset", String(offset));
  return query;
}

/** 202 {id, status: "queued"}; a 400 names the refused field. */
export const submitCalibration = (body) => request("POST", "/api/calibrations", body);

export const getCalibration = async (id) => (await request("GET", `/api/calibrations/${id}`)).body;

export const listCalibrations = async (filter) =>
  (await request("GET", `/api/calibrations?${pageQuery(filter)}`)).body;

export const cancelCalibration = (id) => request("DELETE", `/api/calibrations/${id}`);

/** {format, profile, native_profile, filename, media_type, text, warnings}. */
export const getMaterial = async (id, format) =>
  (await request("GET", `/api/calibrations/${id}/material?format=${encodeURIComponent(format)}`))
    .body;

/** 202 {id, status, runs}. */
export const submitSweep = (body) => request("POST", "/api/sweeps", body);

export const getSweep = async (id) => (await request("GET", `/api/sweeps/${id}`)).body;

export async function listSweeps({ limit = 50, offset = 0 } = {}) {
  const query = new URLSearchParams({ limit: String(limit), offset: String(offset) });
  return (await request("GET", `/api/sweeps?${query}`)).body;
}

/** What each run of a sweep measured: {items: [{run_id, friction_deg, ..., peak_friction_deg}]}. */
export const getSweepMeasurements = async (id) =>
  (await request("GET", `/api/sweeps/${id}/measurements`)).body;

export async function listCorrelations({ sweepId } = {}) {
  const query = sweepId ? `?sweep_id=${sweepId}` : "";
  return (await request("GET", `/api/correlations${query}`)).body;
}

/** 202 {id, status, runs}; a 422 names the refused field. */
export const submitSoilReport = (body) => request("POST", "/api/soil_reports", body);

export const getSoilReport = async (id) => (await request("GET", `/api/soil_reports/${id}`)).body;

export async function listSoilReports({ limit = 50, offset = 0 } = {}) {
  const query = new URLSearchParams({ limit: String(limit), offset: String(offset) });
  return (await request("GET", `/api/soil_reports?${query}`)).body;
}

export const cancelSoilReport = (id) => request("DELETE", `/api/soil_reports/${id}`);

/** {soil_report_id, format, filename, media_type, text}; format "csv" or "plaxis". */
export const getSoilReportExport = async (id, format) =>
  (await request("GET", `/api/soil_reports/${id}/export?format=${encodeURIComponent(format)}`))
    .body;

export const isActive = (status) => status === "queued" || status === "running";
