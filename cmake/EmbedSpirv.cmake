# cmake -DSPV=in.spv -DOUT=out.cpp -DVAR=name -P EmbedSpirv.cmake
# Writes the SPIR-V words as a uint32_t array (SPIR-V is a stream of little-endian 32-bit words).
file(READ ${SPV} hex HEX)
string(LENGTH "${hex}" hex_len)
math(EXPR byte_count "${hex_len} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])([0-9a-f][0-9a-f])([0-9a-f][0-9a-f])([0-9a-f][0-9a-f])"
       "0x\\4\\3\\2\\1u," words "${hex}")
file(WRITE ${OUT}.tmp "#include <cstddef>\n#include <cstdint>\nextern const uint32_t ${VAR}_spv[];\nextern const size_t ${VAR}_spv_size;\nalignas(4) const uint32_t ${VAR}_spv[] = {${words}};\nconst size_t ${VAR}_spv_size = ${byte_count};\n")
file(RENAME ${OUT}.tmp ${OUT})
