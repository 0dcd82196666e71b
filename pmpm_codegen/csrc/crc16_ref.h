/* crc16_ref.h: CRC-16/CCITT-FALSE written out for the C test harnesses (an oracle beside the generated one). */
#ifndef PMPM_CRC16_REF_H
#define PMPM_CRC16_REF_H

#include <stddef.h>
#include <stdint.h>

static uint16_t crc16(const uint8_t *d, size_t n)
{
    uint16_t crc = 0xFFFFu;
    size_t i;
    int b;
    for (i = 0; i < n; ++i) {
        crc ^= (uint16_t)(d[i] << 8);
        for (b = 0; b < 8; ++b) {
            crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
        }
    }
    return crc;
}

#endif
