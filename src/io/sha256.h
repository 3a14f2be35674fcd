/* SHA-256 (FIPS 180-4) of a byte buffer: the report names its vehicle file
 * by its digest (SPEC 4.18). */
#ifndef BC_SHA256_H
#define BC_SHA256_H

#include <stddef.h>

/* hex: 64 lowercase hexadecimal digits and a NUL. */
void bc_sha256_hex(const void *data, size_t len, char hex[65]);

#endif
