/* hal_qemu_replay.c: the emulated valve board of the tests (QEMU mps2-an386, ARM semihosting).
 *
 * Instead of sensors it replays a recorded input sequence, one record per tick, from the file named
 * by the second semihosting argument (QEMU: -semihosting-config enable=on,target=native,arg=fw,arg=FILE):
 *   header  "PMPMRPL1", uint32 n_samples, uint32 record_bytes (= 28)
 *   record  uint32 k, float32 theta[3] (rad), float32 p[3] (Pa gauge)       (little-endian)
 *           k | 0x80000000: PMPM_PARAMS_SIZE bytes of a runtime parameter block follow the record, for
 *           pmpm_hal_read_params at that tick (read from the file into the caller's buffer: no copy here)
 * and instead of valves it prints, per sample, one line on the semihosting console:
 *   S <k> <status, hex> <duty[0..5] as IEEE-754 float bits, hex> <profile ticks>
 * The tick is the next record (no waiting). Profiling uses SysTick on the processor clock; under
 * QEMU -icount shift=0 one instruction is one virtual ns, so ticks count instructions. At start it
 * prints a calibration line "CAL <ticks of an empty profile> <ticks of a loop> <instructions of that
 * loop>"; at the end "STACK <bytes of stack ever used>" and "END <samples>", then exits QEMU (status 0;
 * 1 after an error line "E ..." or a fault).
 */
#include <stdint.h>
#include <string.h>

#include "pmpm_hal.h"
#include "pmpm_params.h"

#define SYS_OPEN 0x01u
#define SYS_CLOSE 0x02u
#define SYS_WRITE0 0x04u
#define SYS_READ 0x06u
#define SYS_GET_CMDLINE 0x15u
#define SYS_EXIT 0x18u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define ADP_STOPPED_RUN_TIME_ERROR 0x20023u

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_MASK 0x00FFFFFFu

#define RECORD_BYTES 28u
#define RECORD_PARAMS 0x80000000u
#define PARAMS_BYTES PMPM_PARAMS_SIZE
#define CAL_LOOPS 50000u
#define HEADER_BYTES 16u /* "PMPMRPL1", n_samples, record_bytes */
#define U32_DIGITS 10    /* decimal digits of the largest uint32_t (4294967295) */
/* words of the semihosting calls' argument blocks */
#define SYS_OPEN_ARGS 3  /* name, mode, name length (SYS_GET_CMDLINE: buffer, length) */
#define SYS_CLOSE_ARGS 1 /* handle */
#define SYS_READ_ARGS 3  /* handle, buffer, length */

uint32_t pmpm_stack_high_water(void); /* startup_cm4.c */
void pmpm_fault_handler(void);

static int replay_file = -1;
static uint32_t n_samples = 0u;
static uint32_t n_done = 0u;
static uint8_t record[RECORD_BYTES];
static uint32_t params_pending = 0u; /* bytes of a parameter block next in the file */
static uint32_t profile_start = 0u;
/* the longest line: an S line of 2 + 10 + 5 + 54 + 11 + 54 + 1 characters. Each line is built in a buffer on
 * the stack of the function that prints it: none of them is on the path of pmpm_ctrl_step, so the worst-case
 * stack (the step's path) does not grow, and static RAM is 160 B smaller than with one static buffer */
#define LINE_BYTES 160u

static uint32_t semihost(uint32_t op, uint32_t arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register uint32_t r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static uint32_t addr(const void *p)
{
    return (uint32_t)(uintptr_t)p;
}

static void put(const char *s)
{
    (void)semihost(SYS_WRITE0, addr(s));
}

static void finish(uint32_t reason)
{
    (void)semihost(SYS_EXIT, reason);
    for (;;) {
    }
}

static void fail(const char *what)
{
    put("E ");
    put(what);
    put("\n");
    finish(ADP_STOPPED_RUN_TIME_ERROR);
}

void pmpm_fault_handler(void)
{
    fail("fault");
}

static char *put_hex(char *o, uint32_t v, int digits)
{
    int i;
    for (i = digits - 1; i >= 0; --i) {
        o[i] = "0123456789abcdef"[v & 0xFu];
        v >>= 4;
    }
    return o + digits;
}

static char *put_dec(char *o, uint32_t v)
{
    char tmp[U32_DIGITS];
    int n = 0;
    do {
        tmp[n++] = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    while (n > 0) {
        *o++ = tmp[--n];
    }
    return o;
}

static uint32_t float_bits(pmpm_real x)
{
    float f = (float)x;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static uint32_t read_u32(const uint8_t *b)
{
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}

static pmpm_real read_f32(const uint8_t *b)
{
    uint32_t u = read_u32(b);
    float f;
    memcpy(&f, &u, sizeof f);
    return (pmpm_real)f;
}

static int read_exactly(void *buf, uint32_t n)
{
    uint32_t args[SYS_READ_ARGS];
    args[0] = (uint32_t)replay_file;
    args[1] = addr(buf);
    args[2] = n;
    return semihost(SYS_READ, addr(args)) == 0u;
}

static void spin(uint32_t n)
{
    __asm__ volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

/* the file name: the second word of the semihosting command line */
static void open_replay(void)
{
    char cmdline[LINE_BYTES];
    uint32_t args[SYS_OPEN_ARGS]; /* SYS_GET_CMDLINE's, then SYS_OPEN's */
    uint8_t header[HEADER_BYTES];
    char *name = cmdline;
    char *end;

    args[0] = addr(cmdline);
    args[1] = LINE_BYTES - 1u;
    if (semihost(SYS_GET_CMDLINE, addr(args)) != 0u) {
        fail("no semihosting command line");
    }
    cmdline[LINE_BYTES - 1u] = '\0';
    while (*name != '\0' && *name != ' ') {
        ++name;
    }
    while (*name == ' ') {
        ++name;
    }
    for (end = name; *end != '\0' && *end != ' '; ++end) {
    }
    *end = '\0';
    if (*name == '\0') {
        fail("no replay file: pass -semihosting-config ...,arg=<elf>,arg=<replay file>");
    }
    args[0] = addr(name);
    args[1] = 1u; /* "rb" */
    args[2] = (uint32_t)(end - name);
    replay_file = (int)semihost(SYS_OPEN, addr(args));
    if (replay_file < 0) {
        fail("cannot open the replay file");
    }
    if (!read_exactly(header, HEADER_BYTES) || memcmp(header, "PMPMRPL1", 8u) != 0 || read_u32(header + 12) != RECORD_BYTES) {
        fail("not a replay file (PMPMRPL1, 28-byte records)");
    }
    n_samples = read_u32(header + 8);
}

void pmpm_hal_init(void)
{
    uint32_t t0;
    uint32_t empty;
    uint32_t loop;
    char line[LINE_BYTES];
    char *o = line;

    SYST_RVR = SYST_MASK;
    SYST_CVR = 0u;
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
    open_replay();

    /* calibration (not through pmpm_hal_profile_*, which mark the controller step in traces) */
    t0 = SYST_CVR;
    empty = (t0 - SYST_CVR) & SYST_MASK;
    t0 = SYST_CVR;
    spin(CAL_LOOPS);
    loop = (t0 - SYST_CVR) & SYST_MASK;
    memcpy(o, "CAL ", 4u);
    o = put_dec(o + 4, empty);
    *o++ = ' ';
    o = put_dec(o, loop);
    *o++ = ' ';
    o = put_dec(o, 2u * CAL_LOOPS);
    *o++ = '\n';
    *o = '\0';
    put(line);
}

int pmpm_hal_wait_tick(void)
{
    if (n_done >= n_samples) {
        return 0;
    }
    if (!read_exactly(record, RECORD_BYTES)) {
        fail("replay file shorter than its header says");
    }
    if ((read_u32(record) & ~RECORD_PARAMS) != n_done) {
        fail("replay records out of order");
    }
    params_pending = (read_u32(record) & RECORD_PARAMS) != 0u ? PARAMS_BYTES : 0u;
    return 1;
}

uint32_t pmpm_hal_read_params(uint8_t *block, uint32_t cap)
{
    uint32_t n = params_pending;
    params_pending = 0u;
    if (n == 0u) {
        return 0u;
    }
    if (n > cap || !read_exactly(block, n)) {
        fail("replay parameter block cut short");
    }
    return n;
}

void pmpm_hal_read_posture(pmpm_real theta[PMPM_NAXES])
{
    int i;
    for (i = 0; i < PMPM_NAXES; ++i) {
        theta[i] = read_f32(record + 4 + 4 * i);
    }
}

void pmpm_hal_read_pressures(pmpm_real p[PMPM_NMUSCLES])
{
    int i;
    for (i = 0; i < PMPM_NMUSCLES; ++i) {
        p[i] = read_f32(record + 16 + 4 * i);
    }
}

void pmpm_hal_write_duties(const pmpm_real duty[PMPM_NDUTY])
{
    (void)duty; /* the emulated board has no valves: pmpm_hal_report sends the duties */
}

void pmpm_hal_profile_begin(void)
{
    profile_start = SYST_CVR;
}

uint32_t pmpm_hal_profile_end(void)
{
    return (profile_start - SYST_CVR) & SYST_MASK; /* SysTick counts down */
}

void pmpm_hal_report(uint32_t sample, const pmpm_real theta[PMPM_NAXES], const pmpm_real p[PMPM_NMUSCLES],
                     const pmpm_real duty[PMPM_NDUTY], uint32_t status, uint32_t profile)
{
    /* "S sample status duty[6] profile theta[3] p[3]", floats as their IEEE bits in hex (exact) */
    char line[LINE_BYTES];
    char *o = line;
    int i;
    *o++ = 'S';
    *o++ = ' ';
    o = put_dec(o, sample);
    *o++ = ' ';
    o = put_hex(o, status, 4);
    for (i = 0; i < PMPM_NDUTY; ++i) {
        *o++ = ' ';
        o = put_hex(o, float_bits(duty[i]), 8);
    }
    *o++ = ' ';
    o = put_dec(o, profile);
    for (i = 0; i < PMPM_NAXES; ++i) {
        *o++ = ' ';
        o = put_hex(o, float_bits(theta[i]), 8);
    }
    for (i = 0; i < PMPM_NMUSCLES; ++i) {
        *o++ = ' ';
        o = put_hex(o, float_bits(p[i]), 8);
    }
    *o++ = '\n';
    *o = '\0';
    put(line);
    ++n_done;
}

void pmpm_hal_stop(void)
{
    char line[LINE_BYTES];
    char *o = line;
    uint32_t args[SYS_CLOSE_ARGS];
    args[0] = (uint32_t)replay_file;
    (void)semihost(SYS_CLOSE, addr(args));
    memcpy(o, "STACK ", 6u);
    o = put_dec(o + 6, pmpm_stack_high_water());
    memcpy(o, "\nEND ", 5u);
    o = put_dec(o + 5, n_done);
    *o++ = '\n';
    *o = '\0';
    put(line);
    finish(ADP_STOPPED_APPLICATION_EXIT);
}
