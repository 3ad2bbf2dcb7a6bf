#pragma once
// The sweep request's fields (sweep_request_table.cpp): a biaxial or triaxial lab spec, its
// fields the lab spec table's, plus a design of particle parameters, declared by a table of its
// own because its two kinds (a grid of values, a Latin hypercube between bounds) are a choice
// inside the request. Validation, the canonical form, the OpenAPI schemas (SweepRequest,
// SweepRequest.design) and the README listing are made from them; calibration/src/sweep_spec.cpp
// binds the canonical request to the runs it makes.

#include "graincal/contract/field_table.hpp"

namespace graincal::contract::detail {

/// Variants: the sweep's test, "biaxial" (plane strain) or "triaxial" (3D). Its /design is
/// embedded: kept as given, read by sweepDesignTable().
const SpecTable& sweepRequestTable();

/// The request's /design (the table sits at "/design"): variants "grid" and "lhs", chosen by
/// /kind.
const SpecTable& sweepDesignTable();

}  // namespace graincal::contract::detail
