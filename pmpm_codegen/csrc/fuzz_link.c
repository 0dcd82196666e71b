/* fuzz_link.c: libFuzzer target of the link's frame parser and the board's session (firmware/pmpm_link.c).
 *
 * The fuzz input is a byte stream fed to one board session, as the USART would deliver it; a SENSORS
 * event is answered (pmpm_link_board_command), a STOP, a PARAMS and a REARM too (a REARM only in a session, answered
 * with result = its sequence number's low bit; PMPM_LINK_ST_REARMED then set exactly when the result is 1). After every event: the reply is a
 * well-formed frame (COBS decodes, CRC holds, this version, a board->host type); an accepted message re-framed by
 * pmpm_link_frame parses back to the same fields; a COMMAND is sent from the session's kept one, every other reply
 * from the buffer lent (pmpm_link_board_stage); the buffers never overflow (ASan). The parameter block's
 * assembly against a model of the rule (pmpm_link.h): a piece is taken (PIECE_REPLY, or the PARAMS event at the
 * block's last byte) only when it starts at 0 or where the block so far ends, and only after consecutive taken
 * pieces; at the PARAMS event the staging buffer holds exactly the model's block. A violation aborts.
 *   clang -fsanitize=fuzzer,address,undefined ... ; ./fuzz_link -runs=1000000
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pmpm_link.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_reply(const uint8_t *f, size_t n)
{
    uint8_t m[PMPM_LINK_MAX_ENCODED];
    long len;
    uint16_t crc;
    if (n < 2u || n > PMPM_LINK_MAX_ENCODED || f[n - 1u] != 0u || memchr(f, 0, n - 1u) != NULL) {
        abort();
    }
    len = pmpm_cobs_decode(f, n - 1u, m, sizeof m);
    if (len < (long)(PMPM_LINK_HEADER + 2u)) {
        abort();
    }
    crc = (uint16_t)(m[len - 2] | (m[len - 1] << 8));
    if (crc != pmpm_link_crc16(m, (size_t)len - 2u) || m[0] != PMPM_LINK_VERSION || (m[1] & 0x80u) == 0u) {
        abort();
    }
}

/* an accepted host->board message, framed again, parses to the same fields */
static void check_roundtrip(const pmpm_link_msg_t *msg)
{
    uint8_t body[PMPM_LINK_MAX_MESSAGE];
    uint8_t f[PMPM_LINK_MAX_ENCODED];
    size_t n = 0, len, i;
    pmpm_link_rx_t rx;
    pmpm_link_msg_t back;
    int r = 0;
    if (msg->type == PMPM_LINK_PARAMS) {
        body[0] = (uint8_t)(msg->offset & 0xFFu);
        body[1] = (uint8_t)(msg->offset >> 8);
        memcpy(body + 2, msg->piece, msg->piece_len);
        n = 2u + msg->piece_len;
    } else if (msg->type == PMPM_LINK_HELLO) {
        body[0] = msg->mode;
        body[1] = msg->n_q;
        body[2] = (uint8_t)(msg->timeout_ms & 0xFFu);
        body[3] = (uint8_t)(msg->timeout_ms >> 8);
        n = 4u;
    } else if (msg->type == PMPM_LINK_SENSORS) {
        memcpy(body, &msg->sample, 4u); /* the host and the board are little-endian */
        memcpy(body + 4, msg->sensors, PMPM_LINK_SENSORS_BODY - 4u);
        n = PMPM_LINK_SENSORS_BODY;
    }
    len = pmpm_link_frame(msg->type, msg->seq, body, n, f, sizeof f);
    if (len == 0u) {
        abort();
    }
    pmpm_link_rx_init(&rx);
    for (i = 0; i < len; ++i) {
        r = pmpm_link_feed(&rx, f[i], &back);
        if (r != 0 && i + 1u != len) {
            abort();
        }
    }
    if (r != 1) {
        abort();
    }
    if (msg->type == PMPM_LINK_PARAMS) {
        if (back.piece != rx.buf + PMPM_LINK_HEADER + 2u || memcmp(back.piece, body + 2, back.piece_len) != 0) {
            abort();
        }
        back.piece = msg->piece;
    }
    if (msg->type == PMPM_LINK_SENSORS) {
        unsigned k;
        if (back.sensors != rx.buf + PMPM_LINK_HEADER + 4u || memcmp(back.sensors, body + 4, PMPM_LINK_SENSORS_BODY - 4u) != 0) {
            abort();
        }
        for (k = 0; k < PMPM_LINK_NSENSORS; ++k) { /* the accessor reads the same bits */
            float v = pmpm_link_sensor(&back, k);
            if (memcmp(&v, body + 4 + 4 * k, 4u) != 0) {
                abort();
            }
        }
        if (pmpm_link_sensor(&back, PMPM_LINK_NSENSORS) != 0.0f) { /* out of range: 0, not a read past the values */
            abort();
        }
        back.sensors = msg->sensors;
    }
    if (memcmp(&back, msg, sizeof back) != 0) {
        abort();
    }
}

/* the reply's type (the reply was checked well-formed) */
static uint8_t reply_type(const pmpm_link_board_t *b)
{
    uint8_t m[PMPM_LINK_MAX_ENCODED];
    return pmpm_cobs_decode(b->reply, b->reply_len - 1u, m, sizeof m) >= 2 ? m[1] : 0u;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static pmpm_link_board_t b;
    static uint8_t staging[PMPM_LINK_PARAMS_BODY], model[PMPM_LINK_PARAMS_BODY];
    static uint8_t out[PMPM_LINK_MAX_TX_ENCODED]; /* the buffer of the replies (the HAL's wait loop lends its own) */
    size_t model_n = 0, i; /* the model: the block so far from consecutive taken pieces */
    pmpm_link_board_init(&b, PMPM_LINK_BOARD_HOST, 100u);
    pmpm_link_board_stage(&b, size > 0u && data[0] == 0xA5u ? NULL : staging, out); /* now and then, no staging buffer */
    if (b.block_n != 0u) {
        abort(); /* a buffer lent holds no block yet */
    }
    for (i = 0; i < size; ++i) {
        int ev = pmpm_link_board_byte(&b, data[i]);
        int taken;
        if (ev == PMPM_LINK_EV_NONE) {
            if (b.reply_len != 0u) {
                abort();
            }
            continue;
        }
        /* a taken piece: the PARAMS event, or a PIECE_REPLY; it must be a valid piece that the rule allows */
        taken = ev == PMPM_LINK_EV_PARAMS || (ev == PMPM_LINK_EV_REPLY && b.reply_len != 0u && reply_type(&b) == PMPM_LINK_PIECE_REPLY);
        if (taken) {
            const pmpm_link_msg_t *m = &b.msg;
            if (m->type != PMPM_LINK_PARAMS || !b.running || b.block == NULL || (m->offset != 0u && m->offset != model_n) ||
                m->piece_len == 0u || m->piece_len > PMPM_LINK_PIECE_MAX || (size_t)m->offset + m->piece_len > sizeof model) {
                abort();
            }
            memcpy(model + m->offset, m->piece, m->piece_len);
            model_n = (size_t)m->offset + m->piece_len;
            if ((ev == PMPM_LINK_EV_PARAMS) != (model_n == sizeof model)) {
                abort(); /* the event comes exactly at the block's last byte */
            }
            if (ev == PMPM_LINK_EV_PARAMS && memcmp(b.block, model, sizeof model) != 0) {
                abort();
            }
            if (ev == PMPM_LINK_EV_PARAMS) {
                model_n = 0u;
            }
        } else {
            model_n = 0u; /* any other frame (a rejected one, a piece refused) ends the block so far */
        }
        if (b.block_n != model_n) {
            abort();
        }
        if (b.restart) { /* a HELLO was accepted */
            check_roundtrip(&b.msg);
            b.restart = 0;
        }
        if (ev == PMPM_LINK_EV_SENSORS) {
            float d[6] = { 0.f, 0.f, 0.f, 0.f, 0.f, 0.f };
            check_roundtrip(&b.msg);
            if (!b.running) {
                abort();
            }
            pmpm_link_board_command(&b, d, 0u, 0u);
        } else if (ev == PMPM_LINK_EV_STOP) {
            pmpm_link_board_stop_reply(&b);
        } else if (ev == PMPM_LINK_EV_PARAMS) {
            check_roundtrip(&b.msg);
            if (!b.running) {
                abort();
            }
            pmpm_link_board_params_reply(&b, b.block[0] == 0u ? 0x1000u : 0u);
        } else if (ev == PMPM_LINK_EV_REARM) {
            const uint32_t result = b.msg.seq & 1u;
            const uint8_t before = b.link_status;
            check_roundtrip(&b.msg);
            if (!b.running) {
                abort();
            }
            pmpm_link_board_rearm_reply(&b, result);
            if (b.link_status != (uint8_t)(before | (result ? PMPM_LINK_ST_REARMED : 0u))) {
                abort();
            }
        }
        if (b.reply_len == 0u) {
            abort();
        }
        check_reply(b.reply, b.reply_len);
        /* a COMMAND (a step's, or the kept one answering a repeat) is sent from the session's command, every other
         * reply from the buffer lent */
        if ((b.reply == b.command) != (reply_type(&b) == PMPM_LINK_COMMAND) || (b.reply != b.command && b.reply != out)) {
            abort();
        }
    }
    return 0;
}
