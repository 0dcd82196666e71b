/* link_host.c: the generated link code (firmware/pmpm_link.c) on the host, driven line by line from
 * stdin, for tests/test_pil.py to compare it with the Python libraries (cobs, crcmod) and to run the
 * board's session on hostile byte streams:
 *   crc HEX      -> "HEX4"        CRC-16/CCITT-FALSE of the bytes
 *   cobs HEX     -> "HEX"         COBS encoding (no delimiter)
 *   uncobs HEX   -> "HEX" | "ERR" COBS decoding
 *   board HEX    -> the bytes fed to one board session: per event "EV <n> <reply HEX>"; a SENSORS event
 *                   is answered with duty[i] = theta/p of the frame (i < 3: theta[i], else p[i-3] / 1e6),
 *                   status = sample, profile = 1000 + sample; a PARAMS event (the piece that completed a
 *                   block) with result = the assembled block's first four bytes (little-endian u32), a REARM
 *                   event with result = the frame's sequence number's low bit; then "END"
 *   staged           -> "HEX"      the staging buffer (the last block assembled, or the pieces so far)
 *   stage            -> "OK"       the staging and reply buffers lent again (pmpm_link_board_stage, as the HAL's wait loop does)
 * The board grants a link timeout up to 30000 ms, reports a watchdog 20 ms beyond it and the reset cause
 * power-on with the flags 0x0e (an STM32F4's after a power-on reset), as a board with a watchdog would.
 * Every output line ends with a newline; the program flushes after each.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pmpm_link.h"

static pmpm_link_board_t board;
static uint8_t staging[PMPM_LINK_PARAMS_BODY]; /* the board's staging buffer of a parameter block (the HAL's) */
static uint8_t reply[PMPM_LINK_MAX_TX_ENCODED]; /* and of its replies */

static size_t unhex(const char *s, uint8_t *out, size_t cap)
{
    size_t n = 0;
    while (s[0] && s[1] && n < cap) {
        unsigned v;
        if (sscanf(s, "%2x", &v) != 1) {
            break;
        }
        out[n++] = (uint8_t)v;
        s += 2;
    }
    return n;
}

static void puthex(const uint8_t *b, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        printf("%02x", b[i]);
    }
}

int main(void)
{
    static char line[1 << 16];
    static uint8_t in[1 << 15], out[1 << 15];
    pmpm_link_board_init(&board, PMPM_LINK_BOARD_HOST, 100u);
    board.clock_hz = 1u;
    board.cal_ticks = 1u;
    board.cal_instructions = 1u;
    board.max_timeout_ms = 30000u;
    board.watchdog_margin_ms = 20u;
    board.reset_cause = PMPM_LINK_RESET_POWER_ON;
    board.reset_flags = 0x0Eu;
    pmpm_link_board_stage(&board, staging, reply);
    while (fgets(line, sizeof line, stdin)) {
        char *arg = strchr(line, ' ');
        size_t n;
        if (arg == NULL) {
            arg = line + strlen(line);
        } else {
            *arg++ = '\0';
        }
        n = unhex(arg, in, sizeof in);
        if (strcmp(line, "crc") == 0) {
            printf("%04x\n", pmpm_link_crc16(in, n));
        } else if (strcmp(line, "cobs") == 0) {
            size_t m = pmpm_cobs_encode(in, n, out, sizeof out);
            puthex(out, m);
            printf("\n");
        } else if (strcmp(line, "uncobs") == 0) {
            long m = pmpm_cobs_decode(in, n, out, sizeof out);
            if (m < 0) {
                printf("ERR\n");
            } else {
                puthex(out, (size_t)m);
                printf("\n");
            }
        } else if (strcmp(line, "board") == 0) {
            size_t i;
            for (i = 0; i < n; ++i) {
                int ev = pmpm_link_board_byte(&board, in[i]);
                if (ev == PMPM_LINK_EV_NONE) {
                    continue;
                }
                if (ev == PMPM_LINK_EV_SENSORS) {
                    float d[6];
                    int j;
                    for (j = 0; j < 3; ++j) {
                        d[j] = pmpm_link_sensor(&board.msg, PMPM_LINK_SENSOR_THETA((unsigned)j));
                        d[3 + j] = pmpm_link_sensor(&board.msg, PMPM_LINK_SENSOR_P((unsigned)j)) / 1e6f;
                    }
                    pmpm_link_board_command(&board, d, board.msg.sample, 1000u + board.msg.sample);
                } else if (ev == PMPM_LINK_EV_STOP) {
                    board.stack_bytes = 42u;
                    pmpm_link_board_stop_reply(&board);
                } else if (ev == PMPM_LINK_EV_PARAMS) {
                    const uint8_t *k = board.block;
                    pmpm_link_board_params_reply(&board, (uint32_t)k[0] | ((uint32_t)k[1] << 8) |
                                                             ((uint32_t)k[2] << 16) | ((uint32_t)k[3] << 24));
                } else if (ev == PMPM_LINK_EV_REARM) {
                    pmpm_link_board_rearm_reply(&board, board.msg.seq & 1u);
                }
                printf("EV %d ", ev);
                puthex(board.reply, board.reply_len);
                printf("\n");
            }
            printf("END\n");
        } else if (strcmp(line, "stage\n") == 0 || strcmp(line, "stage") == 0) {
            pmpm_link_board_stage(&board, staging, reply);
            printf("OK\n");
        } else if (strcmp(line, "staged\n") == 0 || strcmp(line, "staged") == 0) {
            puthex(staging, sizeof staging);
            printf("\n");
        } else {
            printf("?\n");
        }
        fflush(stdout);
    }
    return 0;
}
