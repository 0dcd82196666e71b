/* stm32f4_regs.h: the STM32F405/407 registers the firmware uses, from the reference manual (RM0090);
 * written here, no vendor package.
 */
#ifndef PMPM_STM32F4_REGS_H
#define PMPM_STM32F4_REGS_H

#include <stdint.h>

#define PMPM_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* RCC (RM0090 7.3) */
#define RCC_BASE 0x40023800u
#define RCC_CR PMPM_REG(RCC_BASE + 0x00u)
#define RCC_PLLCFGR PMPM_REG(RCC_BASE + 0x04u)
#define RCC_CFGR PMPM_REG(RCC_BASE + 0x08u)
#define RCC_AHB1ENR PMPM_REG(RCC_BASE + 0x30u)
#define RCC_APB1ENR PMPM_REG(RCC_BASE + 0x40u)
#define RCC_APB2ENR PMPM_REG(RCC_BASE + 0x44u)
#define RCC_CSR PMPM_REG(RCC_BASE + 0x74u) /* reset flags 31..25 (pmpm_watchdog.h), RMVF 24, LSIRDY 1, LSION 0 */
#define RCC_CR_HSEON (1u << 16)
#define RCC_CR_HSERDY (1u << 17)
#define RCC_CR_PLLON (1u << 24)
#define RCC_CR_PLLRDY (1u << 25)
#define RCC_PLLCFGR_SRC_HSE (1u << 22)
#define RCC_CFGR_SW_PLL 2u
#define RCC_CFGR_SWS_MASK (3u << 2)
#define RCC_CFGR_SWS_PLL (2u << 2)
#define RCC_CFGR_PPRE1_DIV4 (5u << 10)
#define RCC_CFGR_PPRE2_DIV2 (4u << 13)
#define RCC_AHB1ENR_GPIOA (1u << 0)
#define RCC_AHB1ENR_GPIOB (1u << 1)
#define RCC_AHB1ENR_GPIOC (1u << 2)
#define RCC_AHB1ENR_GPIOD (1u << 3)
#define RCC_AHB1ENR_GPIOE (1u << 4)
#define RCC_APB1ENR_TIM2 (1u << 0)
#define RCC_APB1ENR_TIM3 (1u << 1)
#define RCC_APB1ENR_TIM4 (1u << 2)
#define RCC_APB1ENR_TIM5 (1u << 3)
#define RCC_APB2ENR_TIM1 (1u << 0)
#define RCC_APB2ENR_TIM8 (1u << 1)
#define RCC_APB2ENR_USART1 (1u << 4)
#define RCC_APB2ENR_ADC1 (1u << 8)
#define RCC_CSR_RMVF (1u << 24)

/* independent watchdog IWDG (19.4), clocked by the LSI; not modelled by QEMU 7.2 (reads 0, writes ignored) */
#define IWDG_BASE 0x40003000u
#define IWDG_KR PMPM_REG(IWDG_BASE + 0x00u)
#define IWDG_PR PMPM_REG(IWDG_BASE + 0x04u)
#define IWDG_RLR PMPM_REG(IWDG_BASE + 0x08u)
#define IWDG_SR PMPM_REG(IWDG_BASE + 0x0Cu)
#define IWDG_KR_UNLOCK 0x5555u /* write access to PR and RLR */
#define IWDG_KR_RELOAD 0xAAAAu /* the counter back to RLR (the feed) */
#define IWDG_KR_START 0xCCCCu  /* start (the LSI is forced on); nothing stops it but a reset */
#define IWDG_SR_PVU (1u << 0)  /* a prescaler update in progress */
#define IWDG_SR_RVU (1u << 1)  /* a reload update in progress */

/* Flash interface (3.9) */
#define FLASH_ACR PMPM_REG(0x40023C00u)
#define FLASH_ACR_LATENCY_5WS 5u
#define FLASH_ACR_PRFTEN (1u << 8)
#define FLASH_ACR_ICEN (1u << 9)
#define FLASH_ACR_DCEN (1u << 10)

/* GPIO (8.4) */
#define GPIOA_BASE 0x40020000u
#define GPIOB_BASE 0x40020400u
#define GPIOC_BASE 0x40020800u
#define GPIOD_BASE 0x40020C00u
#define GPIOE_BASE 0x40021000u
#define GPIO_MODER(b) PMPM_REG((b) + 0x00u)
#define GPIO_OSPEEDR(b) PMPM_REG((b) + 0x08u)
#define GPIO_PUPDR(b) PMPM_REG((b) + 0x0Cu)
#define GPIO_AFRL(b) PMPM_REG((b) + 0x20u)
#define GPIO_AFRH(b) PMPM_REG((b) + 0x24u)
#define GPIO_MODE_ANALOG 3u
#define GPIO_MODE_AF 2u

/* USART1 (30.6) */
#define USART1_BASE 0x40011000u
#define USART_SR(b) PMPM_REG((b) + 0x00u)
#define USART_DR(b) PMPM_REG((b) + 0x04u)
#define USART_BRR(b) PMPM_REG((b) + 0x08u)
#define USART_CR1(b) PMPM_REG((b) + 0x0Cu)
#define USART_CR2(b) PMPM_REG((b) + 0x10u)
#define USART_CR3(b) PMPM_REG((b) + 0x14u)
#define USART_SR_FE (1u << 1)
#define USART_SR_NE (1u << 2)
#define USART_SR_ORE (1u << 3)
#define USART_SR_RXNE (1u << 5)
#define USART_SR_TC (1u << 6)
#define USART_SR_TXE (1u << 7)
#define USART_CR1_RE (1u << 2)
#define USART_CR1_TE (1u << 3)
#define USART_CR1_UE (1u << 13)
#define USART_CR1_OVER8 (1u << 15)

/* the timers the board file may name: advanced-control TIM1, TIM8 (17.4), general-purpose TIM2..TIM5 (18.4; TIM2
 * and TIM5 32 bit); the same register layout for what the HAL uses */
#define TIM1_BASE 0x40010000u
#define TIM2_BASE 0x40000000u
#define TIM3_BASE 0x40000400u
#define TIM4_BASE 0x40000800u
#define TIM5_BASE 0x40000C00u
#define TIM8_BASE 0x40010400u
#define TIM_CR1(b) PMPM_REG((b) + 0x00u)
#define TIM_SMCR(b) PMPM_REG((b) + 0x08u)
#define TIM_EGR(b) PMPM_REG((b) + 0x14u)
#define TIM_CCMR1(b) PMPM_REG((b) + 0x18u)
#define TIM_CCMR2(b) PMPM_REG((b) + 0x1Cu)
#define TIM_CCER(b) PMPM_REG((b) + 0x20u)
#define TIM_CNT(b) PMPM_REG((b) + 0x24u)
#define TIM_PSC(b) PMPM_REG((b) + 0x28u)
#define TIM_ARR(b) PMPM_REG((b) + 0x2Cu)
#define TIM_CCR(b, ch) PMPM_REG((b) + 0x34u + 4u * (uint32_t)(ch)) /* ch 0..3 = CCR1..CCR4 */
#define TIM_BDTR(b) PMPM_REG((b) + 0x44u) /* TIM1, TIM8 only */
#define TIM_CR1_CEN (1u << 0)
#define TIM_CR1_ARPE (1u << 7)
#define TIM_EGR_UG (1u << 0)
#define TIM_CCMR_PWM1_PRELOAD 0x68u /* OCxM = 110 (PWM mode 1), OCxPE: for channel 1/3 (<< 8 for 2/4) */
#define TIM_SMCR_SMS_ENCODER3 3u     /* encoder mode 3: counts on both edges of TI1 and TI2 */
#define TIM_CCMR1_CC1S_TI1 1u        /* CC1 an input, on TI1 */
#define TIM_CCMR1_CC2S_TI2 (1u << 8) /* CC2 an input, on TI2 */
#define TIM_CCER_CC1P (1u << 1)      /* TI1 inverted: in an encoder mode, the count's direction */
#define TIM_BDTR_MOE (1u << 15)      /* main output enable of an advanced-control timer */

/* ADC1 (13.13) */
#define ADC1_BASE 0x40012000u
#define ADC_SR(b) PMPM_REG((b) + 0x00u)
#define ADC_CR1(b) PMPM_REG((b) + 0x04u)
#define ADC_CR2(b) PMPM_REG((b) + 0x08u)
#define ADC_SMPR1(b) PMPM_REG((b) + 0x0Cu)
#define ADC_SMPR2(b) PMPM_REG((b) + 0x10u)
#define ADC_SQR1(b) PMPM_REG((b) + 0x2Cu)
#define ADC_SQR3(b) PMPM_REG((b) + 0x34u)
#define ADC_DR(b) PMPM_REG((b) + 0x4Cu)
#define ADC_CCR PMPM_REG(0x40012304u)
#define ADC_SR_EOC (1u << 1)
#define ADC_CR2_ADON (1u << 0)
#define ADC_CR2_SWSTART (1u << 30)
#define ADC_CCR_ADCPRE_DIV4 (1u << 16)

/* Cortex-M4 system (ARMv7-M ARM) */
#define SYST_CSR PMPM_REG(0xE000E010u)
#define SYST_RVR PMPM_REG(0xE000E014u)
#define SYST_CVR PMPM_REG(0xE000E018u)
#define SYST_MASK 0x00FFFFFFu
#define SYST_CSR_ENABLE_CPUCLK 5u /* ENABLE | CLKSOURCE (processor clock), no interrupt */
#define SCB_CPACR PMPM_REG(0xE000ED88u)
/* debug support (RM0090 38.16.4): the IWDG frozen while the core is halted by a debugger */
#define DBGMCU_APB1_FZ PMPM_REG(0xE0042008u)
#define DBGMCU_APB1_FZ_IWDG_STOP (1u << 12)

#endif /* PMPM_STM32F4_REGS_H */
