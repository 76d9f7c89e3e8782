// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320: the one of zlib, gzip and PNG), for the
// checkpoints' records. It finds every error burst of up to 32 bits, so every changed byte. It guards
// against accidental damage only: it is no signature, anyone who edits a file can compute it again.
#pragma once

#include <cstdint>
#include <string_view>

namespace kestrel {

// The CRC of `bytes` following `crc`, the CRC of what came before (0 for nothing): crc32(b, crc32(a))
// is crc32 of a then b. crc32("123456789") is 0xCBF43926.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

} // namespace kestrel
