#pragma once
// The lab spec's fields (lab_spec_table.cpp): what validation, canonicalisation, the OpenAPI
// schema, the page's form and the README listing are made from. lab/ reads a spec into the
// engine's structs with it (graincal/lab/lab_spec.hpp).

#include "graincal/contract/field_table.hpp"

namespace graincal::service::detail {

const SpecTable& labSpecTable();

}  // namespace graincal::service::detail
