// The text of idl/wns.idl, embedded at build time (idl/embed_text.cmake):
// the schema a recording carries for each topic (MCAP omgidl encoding).
#pragma once

namespace wns::idl {

extern const char* const kWnsIdl;

}  // namespace wns::idl
