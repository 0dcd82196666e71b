/* hal_stm32f4.c: the valve board on an STM32F405 (Netduino Plus 2 pinout; QEMU machine netduinoplus2).
 * Implements include/pmpm_hal.h, register level (stm32f4_regs.h), polling, no interrupt, static memory.
 *
 *   clock    HSE 25 MHz -> PLL 168 MHz (AHB 168, APB1 42, APB2 84 MHz), flash 5 wait states; if the HSE or
 *            the PLL does not become ready within a bounded wait, the board stays on the 16 MHz HSI and
 *            reports PMPM_LINK_ST_CLOCK_FALLBACK (QEMU does not model the RCC: there it always falls back).
 *   link     USART1, PA9 TX / PA10 RX (AF7), 8N1, PMPM_STM32_BAUD (default 921600), the protocol of
 *            pmpm_link.h. Every tick is a SENSORS frame: pmpm_hal_wait_tick returns when one arrives,
 *            answering HELLO, STOP, repeats and bad frames itself. No valid frame within the session's
 *            timeout (HELLO, default PMPM_STM32_LINK_TIMEOUT_MS) closes every valve and sets
 *            PMPM_LINK_ST_TIMEOUT in the next COMMAND.
 *   valves   TIM3 CH1..CH4 on PC6..PC9 (AF2): inlet 0, 1, 2, outlet 0; TIM4 CH1, CH2 on PB6, PB7 (AF2):
 *            outlet 1, 2. PWM mode 1 at PMPM_HAL_TICK_HZ (one period per sample), 1 us steps (PWM_STEPS per period).
 *   pressure ADC1 IN0..IN2 on PA0..PA2, 84-cycle sampling, one software-started conversion each, scaled by
 *            PMPM_STM32_ADC_PA_PER_COUNT and PMPM_STM32_ADC_OFFSET_COUNTS (the rig's transducers); used
 *            when PMPM_STM32_PRESSURE_ADC=1 (the rig image), else the pressures come in the SENSORS frame
 *            (processor in the loop).
 *   profile  SysTick free running on the processor clock (24 bit); HELLO_REPLY carries a calibration (the
 *            ticks of a loop of known instruction count) so the host converts ticks to instructions.
 *   watchdog the IWDG, fed only by a completed step (the rule, the timeout and why: pmpm_watchdog.h): started
 *            and fed by the first COMMAND sent, fed by every COMMAND after it, and, while every valve is
 *            closed (the link's timeout, STOP), by the safe step of the wait loop once a sample period; its
 *            timeout is the session's link timeout + PMPM_WDG_MARGIN_SAMPLES samples at the fastest LSI
 *            (70 ms for 50 ms at Ts 5 ms). The fault handler closes every valve and stops feeding it, so a
 *            fault after the first step ends in a watchdog reset.
 *   reset    RCC_CSR's reset flags are read first thing at init and cleared (RMVF); HELLO_REPLY reports
 *            the cause (pmpm_wdg_reset_cause) and the flags. Every start, a watchdog reset's too, is in the
 *            safe state, every valve closed (the config has no venting option): from reset to pins_init the
 *            valve pins are undriven GPIO inputs (a valve driver must read that as closed, e.g. by a
 *            pull-down), then the outputs of TIM3/TIM4, disabled until timer_pwm_init has set every compare
 *            register to 0 (closed) and started them. QEMU 7.2 models neither the IWDG nor the RCC: the
 *            registers read 0 (no flag: cause unknown; IWDG_SR never busy) and the watchdog never bites
 *            there, so its rule is tested on the host (tests/test_watchdog.py). It stops while a debugger
 *            halts the core (DBGMCU_APB1_FZ.DBG_IWDG_STOP), so a breakpoint causes no reset.
 */
#include <stdint.h>
#include <string.h>

#include "pmpm_hal.h"
#include "pmpm_link.h"
#include "pmpm_watchdog.h"
#include "stm32f4_regs.h"

#ifndef PMPM_STM32_BAUD
#define PMPM_STM32_BAUD 921600u
#endif
#ifndef PMPM_STM32_LINK_TIMEOUT_MS
#define PMPM_STM32_LINK_TIMEOUT_MS 50u
#endif
#ifndef PMPM_STM32_PRESSURE_ADC
#define PMPM_STM32_PRESSURE_ADC 0
#endif
#ifndef PMPM_STM32_ADC_PA_PER_COUNT
#define PMPM_STM32_ADC_PA_PER_COUNT 244.140625f /* 0 .. 10 bar gauge over the 12-bit range */
#endif
#ifndef PMPM_STM32_ADC_OFFSET_COUNTS
#define PMPM_STM32_ADC_OFFSET_COUNTS 0.0f
#endif

#define HSE_HZ 25000000u
#define HSI_HZ 16000000u
#define PLL_HZ 168000000u
#define READY_WAIT 200000u       /* polls of a ready flag before giving up */
#define ADC_WAIT 10000u          /* polls of EOC */
#define PWM_STEPS 5000u          /* timer counts per PWM period */
#define CAL_LOOPS 50000u
#define POLL_GAP 50u              /* spin passes between two polls of the USART */
#define TIM_CHANNELS 4           /* capture/compare channels of a general-purpose timer (TIM3, TIM4) */
#define PC_TIM3_FIRST 6u         /* PC6..PC9: TIM3 CH1..CH4 */
#define PC_TIM3_LAST 9u

#if PMPM_LINK_NAXES != PMPM_NAXES || PMPM_LINK_NMUSCLES != PMPM_NMUSCLES || PMPM_LINK_NDUTY != PMPM_NDUTY
#error "pmpm_link.h and pmpm_model.h disagree on the sizes of the posture, the pressures or the duties"
#endif

uint32_t pmpm_stack_high_water(void); /* startup_stm32f4.c */
void pmpm_fault_handler(void);
int pmpm_hal_link_restart(uint8_t *mode);
const pmpm_link_msg_t *pmpm_hal_link_message(void);
uint32_t pmpm_link_params(const uint8_t *block, uint32_t len); /* main_pil.c */
uint32_t pmpm_link_rearm(void); /* main_pil.c */

static pmpm_link_board_t link;
static pmpm_wdg_t wdg;
static uint32_t core_hz = HSI_HZ; /* PLL_HZ once the PLL runs (clock_init), else the HSI: the buses' clocks follow */
#define CLOCK_FALLBACK (core_hz != PLL_HZ)
#define APB1_HZ (CLOCK_FALLBACK ? HSI_HZ : PLL_HZ / 4u)
#define APB2_HZ (CLOCK_FALLBACK ? HSI_HZ : PLL_HZ / 2u)
static uint32_t profile_start;
static uint32_t adc_timeouts;

static void spin(uint32_t n)
{
    __asm__ volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

static int wait_set(volatile uint32_t *reg, uint32_t mask, uint32_t value)
{
    uint32_t i;
    for (i = 0; i < READY_WAIT; ++i) {
        if ((*reg & mask) == value) {
            return 1;
        }
    }
    return 0;
}

static void clock_init(void)
{
    RCC_CR |= RCC_CR_HSEON;
    if (!wait_set(&RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY)) {
        RCC_CR &= ~RCC_CR_HSEON;
        return; /* stay on the HSI */
    }
    /* PLL: 25 MHz / M 25 * N 336 / P 2 = 168 MHz, / Q 7 = 48 MHz */
    RCC_PLLCFGR = 25u | (336u << 6) | (0u << 16) | RCC_PLLCFGR_SRC_HSE | (7u << 24);
    RCC_CR |= RCC_CR_PLLON;
    if (!wait_set(&RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY)) {
        return;
    }
    FLASH_ACR = FLASH_ACR_LATENCY_5WS | FLASH_ACR_PRFTEN | FLASH_ACR_ICEN | FLASH_ACR_DCEN;
    RCC_CFGR = (RCC_CFGR & ~0xFFF3u) | RCC_CFGR_PPRE1_DIV4 | RCC_CFGR_PPRE2_DIV2 | RCC_CFGR_SW_PLL;
    if (!wait_set(&RCC_CFGR, RCC_CFGR_SWS_MASK, RCC_CFGR_SWS_PLL)) {
        RCC_CFGR &= ~3u;
        return;
    }
    core_hz = PLL_HZ; /* APB1 PLL_HZ / 4, APB2 PLL_HZ / 2 */
}

static void gpio_af(uint32_t base, uint32_t pin, uint32_t af)
{
    GPIO_MODER(base) = (GPIO_MODER(base) & ~(3u << (2u * pin))) | (GPIO_MODE_AF << (2u * pin));
    GPIO_OSPEEDR(base) |= 2u << (2u * pin);
    if (pin < 8u) {
        GPIO_AFRL(base) = (GPIO_AFRL(base) & ~(0xFu << (4u * pin))) | (af << (4u * pin));
    } else {
        GPIO_AFRH(base) = (GPIO_AFRH(base) & ~(0xFu << (4u * (pin - 8u)))) | (af << (4u * (pin - 8u)));
    }
}

static void pins_init(void)
{
    uint32_t pin;
    RCC_AHB1ENR |= RCC_AHB1ENR_GPIOA | RCC_AHB1ENR_GPIOB | RCC_AHB1ENR_GPIOC;
    gpio_af(GPIOA_BASE, 9u, 7u);  /* USART1 TX */
    gpio_af(GPIOA_BASE, 10u, 7u); /* USART1 RX */
    GPIO_PUPDR(GPIOA_BASE) = (GPIO_PUPDR(GPIOA_BASE) & ~(3u << 20)) | (1u << 20); /* RX pulled up */
    for (pin = PC_TIM3_FIRST; pin <= PC_TIM3_LAST; ++pin) {
        gpio_af(GPIOC_BASE, pin, 2u); /* TIM3 CH1..CH4 */
    }
    gpio_af(GPIOB_BASE, 6u, 2u); /* TIM4 CH1 */
    gpio_af(GPIOB_BASE, 7u, 2u); /* TIM4 CH2 */
    for (pin = 0u; pin < PMPM_NMUSCLES; ++pin) {
        GPIO_MODER(GPIOA_BASE) |= GPIO_MODE_ANALOG << (2u * pin); /* ADC1 IN0..IN2: a pressure per muscle */
    }
}

static void usart_init(void)
{
    RCC_APB2ENR |= RCC_APB2ENR_USART1;
    USART_CR1(USART1_BASE) = 0u;
    USART_BRR(USART1_BASE) = (APB2_HZ + PMPM_STM32_BAUD / 2u) / PMPM_STM32_BAUD; /* 16x oversampling */
    USART_CR2(USART1_BASE) = 0u;
    USART_CR3(USART1_BASE) = 0u;
    USART_CR1(USART1_BASE) = USART_CR1_UE | USART_CR1_TE | USART_CR1_RE;
}

static void send(const uint8_t *b, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        while ((USART_SR(USART1_BASE) & USART_SR_TXE) == 0u) {
        }
        USART_DR(USART1_BASE) = b[i];
    }
}

static void timer_pwm_init(uint32_t base, int channels)
{
    uint32_t timer_hz = (APB1_HZ == core_hz) ? APB1_HZ : 2u * APB1_HZ; /* x2 when APB1 is divided */
    int ch;
    TIM_CR1(base) = 0u;
    TIM_PSC(base) = timer_hz / (PWM_STEPS * PMPM_HAL_TICK_HZ) - 1u;
    TIM_ARR(base) = PWM_STEPS - 1u;
    TIM_CCMR1(base) = TIM_CCMR_PWM1_PRELOAD | (TIM_CCMR_PWM1_PRELOAD << 8);
    TIM_CCMR2(base) = channels > 2 ? (TIM_CCMR_PWM1_PRELOAD | (TIM_CCMR_PWM1_PRELOAD << 8)) : 0u;
    for (ch = 0; ch < TIM_CHANNELS; ++ch) {
        TIM_CCR(base, ch) = 0u; /* closed */
    }
    TIM_CCER(base) = channels > 2 ? 0x1111u : 0x0011u;
    TIM_EGR(base) = TIM_EGR_UG;
    TIM_CR1(base) = TIM_CR1_ARPE | TIM_CR1_CEN;
}

static void close_valves(void)
{
    int ch;
    for (ch = 0; ch < TIM_CHANNELS; ++ch) {
        TIM_CCR(TIM3_BASE, ch) = 0u;
    }
    TIM_CCR(TIM4_BASE, 0) = 0u;
    TIM_CCR(TIM4_BASE, 1) = 0u;
}

static void adc_init(void)
{
    RCC_APB2ENR |= RCC_APB2ENR_ADC1;
    ADC_CCR = ADC_CCR_ADCPRE_DIV4;
    ADC_CR1(ADC1_BASE) = 0u;                            /* 12 bit, no scan */
    ADC_SMPR2(ADC1_BASE) = (4u << 0) | (4u << 3) | (4u << 6); /* 84 cycles on IN0..IN2 */
    ADC_SQR1(ADC1_BASE) = 0u;                           /* one conversion */
    ADC_CR2(ADC1_BASE) = ADC_CR2_ADON;
}

#if PMPM_STM32_PRESSURE_ADC
static uint32_t adc_read(uint32_t channel)
{
    uint32_t i;
    ADC_SQR3(ADC1_BASE) = channel;
    ADC_SR(ADC1_BASE) = 0u;
    ADC_CR2(ADC1_BASE) = ADC_CR2_ADON | ADC_CR2_SWSTART;
    for (i = 0; i < ADC_WAIT && (ADC_SR(ADC1_BASE) & ADC_SR_EOC) == 0u; ++i) {
    }
    if (i == ADC_WAIT) {
        ++adc_timeouts;
    }
    return ADC_DR(ADC1_BASE) & 0xFFFu;
}
#endif

/* what pmpm_watchdog.c decided (PMPM_WDG_*), in its order */
static void watchdog(uint32_t act)
{
    if (act & PMPM_WDG_SAFE_STEP) {
        close_valves();
    }
    if (act & PMPM_WDG_START) {
        DBGMCU_APB1_FZ |= DBGMCU_APB1_FZ_IWDG_STOP; /* frozen while a debugger halts the core */
        IWDG_KR = IWDG_KR_START;
    }
    if (act & PMPM_WDG_PROGRAM) {
        IWDG_KR = IWDG_KR_RELOAD; /* a full count at the old values for the update's few LSI cycles */
        (void)wait_set(&IWDG_SR, IWDG_SR_PVU | IWDG_SR_RVU, 0u); /* a previous update done (bounded) */
        IWDG_KR = IWDG_KR_UNLOCK;
        IWDG_PR = wdg.pr;
        IWDG_RLR = wdg.rlr;
        (void)wait_set(&IWDG_SR, IWDG_SR_PVU | IWDG_SR_RVU, 0u); /* in effect before the feed below */
    }
    if (act & PMPM_WDG_FEED) {
        IWDG_KR = IWDG_KR_RELOAD;
    }
}

/* every valve closed, and the watchdog fed no more: once it runs, the board resets with the valves closed */
void pmpm_fault_handler(void)
{
    close_valves();
    for (;;) {
    }
}

void pmpm_hal_init(void)
{
    uint32_t t0;
    uint32_t loop;
    uint32_t csr = RCC_CSR; /* why this start: the flags of the reset, read before anything else */
    RCC_CSR = csr | RCC_CSR_RMVF; /* cleared, so the next start reads only its own */
    SCB_CPACR |= 0xFu << 20; /* the FPU (startup did it already; harmless) */
    clock_init();
    pins_init();
    RCC_APB1ENR |= RCC_APB1ENR_TIM3 | RCC_APB1ENR_TIM4;
    timer_pwm_init(TIM3_BASE, 4);
    timer_pwm_init(TIM4_BASE, 2);
    adc_init();
    SYST_RVR = SYST_MASK;
    SYST_CVR = 0u;
    SYST_CSR = SYST_CSR_ENABLE_CPUCLK;
    usart_init();
    pmpm_link_board_init(&link, PMPM_LINK_BOARD_STM32F4, PMPM_STM32_LINK_TIMEOUT_MS);
    link.reset_cause = pmpm_wdg_reset_cause(csr);
    link.reset_flags = (uint8_t)((csr & PMPM_WDG_CSR_FLAGS) >> 24);
    link.watchdog_margin_ms = (uint16_t)pmpm_wdg_timeout_ms(0u, PMPM_LINK_SAMPLE_US);
    link.max_timeout_ms = pmpm_wdg_max_link_timeout_ms(PMPM_LINK_SAMPLE_US);
    pmpm_wdg_init(&wdg, PMPM_LINK_SAMPLE_US, core_hz / PMPM_HAL_TICK_HZ);
    t0 = SYST_CVR;
    spin(CAL_LOOPS);
    loop = (t0 - SYST_CVR) & SYST_MASK;
    link.clock_hz = core_hz;
    link.cal_ticks = loop;
    link.cal_instructions = 2u * CAL_LOOPS; /* subs + bne per pass */
    if (CLOCK_FALLBACK) {
        link.link_status |= PMPM_LINK_ST_CLOCK_FALLBACK;
    }
}

int pmpm_hal_wait_tick(void)
{
    /* a parameter block's pieces are assembled here, in this frame, and the replies written: the wait never
     * overlaps the control step, so neither costs static RAM (a block not complete when the sample comes is
     * abandoned; the COMMAND, sent after the step, is the session's own) */
    uint8_t block[PMPM_LINK_PARAMS_BODY];
    uint8_t reply[PMPM_LINK_MAX_TX_ENCODED];
    uint32_t last = SYST_CVR;
    uint32_t idle_ticks = 0u; /* since the last valid frame */
    int timed_out = 0;
    pmpm_link_board_stage(&link, block, reply);
    for (;;) {
        uint32_t sr = USART_SR(USART1_BASE);
        uint8_t byte;
        int ev;
        if ((sr & USART_SR_RXNE) == 0u) {
            uint32_t now;
            uint32_t dt;
            /* poll the USART at most every POLL_GAP loop passes (~0.6 us at 168 MHz, a 20th of a byte at
             * 921600 baud): under QEMU every peripheral read takes the emulator's global lock, and a tight
             * polling loop starves the thread that delivers the received bytes (measured: 0.7 ms a byte) */
            spin(POLL_GAP);
            now = SYST_CVR;
            dt = (last - now) & SYST_MASK;
            idle_ticks += dt;
            last = now;
            if (link.running && !timed_out && idle_ticks / (core_hz / 1000u) >= link.timeout_ms) {
                close_valves();
                pmpm_wdg_safe_state(&wdg);
                link.link_status |= PMPM_LINK_ST_TIMEOUT;
                timed_out = 1;
            }
            watchdog(pmpm_wdg_idle(&wdg, dt)); /* a safe step once a sample period while every valve is closed */
            continue;
        }
        byte = (uint8_t)(USART_DR(USART1_BASE) & 0xFFu); /* also clears ORE/FE/NE: the CRC rejects the frame */
        ev = pmpm_link_board_byte(&link, byte);
        if (ev == PMPM_LINK_EV_NONE) {
            continue;
        }
        if (link.rx.last_type != 0u || ev != PMPM_LINK_EV_REPLY) {
            idle_ticks = 0u; /* a frame with a valid CRC */
            timed_out = 0;
        }
        if (CLOCK_FALLBACK) {
            link.link_status |= PMPM_LINK_ST_CLOCK_FALLBACK;
        }
        if (ev == PMPM_LINK_EV_SENSORS) {
            pmpm_link_board_stage(&link, NULL, NULL); /* the buffers end with this frame */
            return 1;
        }
        if (ev == PMPM_LINK_EV_STOP) {
            close_valves();
            pmpm_wdg_safe_state(&wdg);
            link.stack_bytes = pmpm_stack_high_water();
            pmpm_link_board_stop_reply(&link);
        }
        if (ev == PMPM_LINK_EV_PARAMS) {
            pmpm_link_board_params_reply(&link, pmpm_link_params(block, PMPM_LINK_PARAMS_BODY));
        }
        if (ev == PMPM_LINK_EV_REARM) {
            pmpm_link_board_rearm_reply(&link, pmpm_link_rearm());
        }
        send(link.reply, link.reply_len);
    }
}

int pmpm_hal_link_restart(uint8_t *mode)
{
    if (!link.restart) {
        return 0;
    }
    link.restart = 0;
    *mode = link.mode;
    return 1;
}

const pmpm_link_msg_t *pmpm_hal_link_message(void)
{
    return &link.msg;
}

void pmpm_hal_read_posture(pmpm_real theta[PMPM_NAXES])
{
    int i;
    for (i = 0; i < PMPM_NAXES; ++i) {
        theta[i] = (pmpm_real)pmpm_link_sensor(&link.msg, PMPM_LINK_SENSOR_THETA((unsigned)i));
    }
}

void pmpm_hal_read_pressures(pmpm_real p[PMPM_NMUSCLES])
{
    int i;
#if PMPM_STM32_PRESSURE_ADC
    for (i = 0; i < PMPM_NMUSCLES; ++i) {
        p[i] = ((pmpm_real)adc_read((uint32_t)i) - (pmpm_real)PMPM_STM32_ADC_OFFSET_COUNTS) *
               (pmpm_real)PMPM_STM32_ADC_PA_PER_COUNT;
    }
#else
    for (i = 0; i < PMPM_NMUSCLES; ++i) {
        p[i] = (pmpm_real)pmpm_link_sensor(&link.msg, PMPM_LINK_SENSOR_P((unsigned)i));
    }
#endif
}

static uint32_t counts(pmpm_real d)
{
    if (!(d > (pmpm_real)0)) { /* NaN, negative, zero: closed */
        return 0u;
    }
    if (d >= (pmpm_real)1) {
        return PWM_STEPS;
    }
    return (uint32_t)(d * (pmpm_real)PWM_STEPS + (pmpm_real)0.5);
}

void pmpm_hal_write_duties(const pmpm_real duty[PMPM_NDUTY])
{
    TIM_CCR(TIM3_BASE, 0) = counts(duty[0]);
    TIM_CCR(TIM3_BASE, 1) = counts(duty[1]);
    TIM_CCR(TIM3_BASE, 2) = counts(duty[2]);
    TIM_CCR(TIM3_BASE, 3) = counts(duty[3]);
    TIM_CCR(TIM4_BASE, 0) = counts(duty[4]);
    TIM_CCR(TIM4_BASE, 1) = counts(duty[5]);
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
    float d[PMPM_NDUTY];
    int i;
    (void)sample; /* the COMMAND carries the sample index of its SENSORS frame */
    (void)theta;
    (void)p;
    for (i = 0; i < PMPM_NDUTY; ++i) {
        d[i] = (float)duty[i];
    }
    if (adc_timeouts != 0u) {
        link.link_status |= PMPM_LINK_ST_ADC_TIMEOUT;
        adc_timeouts = 0u;
    }
    pmpm_link_board_command(&link, d, status, profile);
    send(link.reply, link.reply_len);
    watchdog(pmpm_wdg_control_step(&wdg, link.timeout_ms)); /* a control step completed */
}

void pmpm_hal_stop(void)
{
    close_valves(); /* (main never ends: its loop has no exit; were it to, the watchdog would reset the board) */
    for (;;) {
    }
}
