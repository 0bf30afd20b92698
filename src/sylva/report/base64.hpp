#pragma once
// Base64 (RFC 4648, with padding) for the data URIs and binary arrays of the report.

#include <cstddef>
#include <string>

namespace sylva {

std::string base64_encode(const void* data, std::size_t bytes);

}  // namespace sylva
