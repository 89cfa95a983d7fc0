#pragma once
// The IDL of each contract as one self-contained text (common.idl inlined, no preprocessor
// lines), as an MCAP `omgidl` schema must be: the match log carries it, so Foxglove and any
// MCAP reader decode the CDR messages without this repository. Generated from idl/*.idl at
// build time (idl/schema_text.cmake).

#include <string_view>

namespace fourlegs::idl {

// `idl_name` is the file's stem ("world_state"); empty for one that does not exist.
std::string_view schema_text(std::string_view idl_name);

}  // namespace fourlegs::idl
