/* The TMS320F28335 registers the port uses, as the project's own map
 * (TI's DSP2833x headers are not needed): word offsets and bit fields from
 * the data sheet (SPRS439 memory map), SPRUG04 (ePWM), SPRUFZ5 (SCI) and
 * SPRUFB0 (system control: CPU timers, PCLKCR, GPIO mux). Every register is
 * 16 bits unless noted; addresses are C28x word addresses. */
#ifndef PASILLO_FIRMWARE_PORT_F28335_F28335_REGS_HPP
#define PASILLO_FIRMWARE_PORT_F28335_F28335_REGS_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace f28335 {

typedef volatile uint16_t Reg16;
typedef volatile uint32_t Reg32;

/* ePWM module (SPRUG04 table 2-1; ePWM1 at 0x6800, each module 0x40 words). */
struct EpwmRegs {
  Reg16 TBCTL;   /* 0x00 time-base control */
  Reg16 TBSTS;   /* 0x01 */
  Reg16 TBPHSHR; /* 0x02 (HRPWM extension) */
  Reg16 TBPHS;   /* 0x03 */
  Reg16 TBCTR;   /* 0x04 */
  Reg16 TBPRD;   /* 0x05 period */
  Reg16 rsvd1;   /* 0x06 */
  Reg16 CMPCTL;  /* 0x07 compare control */
  Reg16 CMPAHR;  /* 0x08 (HRPWM extension) */
  Reg16 CMPA;    /* 0x09 compare A */
  Reg16 CMPB;    /* 0x0A */
  Reg16 AQCTLA;  /* 0x0B action qualifier, output A */
  Reg16 AQCTLB;  /* 0x0C */
  Reg16 AQSFRC;  /* 0x0D */
  Reg16 AQCSFRC; /* 0x0E */
  Reg16 DBCTL;   /* 0x0F dead band (bypassed at reset) */
  Reg16 DBRED;   /* 0x10 */
  Reg16 DBFED;   /* 0x11 */
  Reg16 TZSEL;   /* 0x12 */
  Reg16 rsvd2;   /* 0x13 */
  Reg16 TZCTL;   /* 0x14 */
  Reg16 TZEINT;  /* 0x15 */
  Reg16 TZFLG;   /* 0x16 */
  Reg16 TZCLR;   /* 0x17 */
  Reg16 TZFRC;   /* 0x18 */
  Reg16 ETSEL;   /* 0x19 */
  Reg16 ETPS;    /* 0x1A */
  Reg16 ETFLG;   /* 0x1B */
  Reg16 ETCLR;   /* 0x1C */
  Reg16 ETFRC;   /* 0x1D */
  Reg16 PCCTL;   /* 0x1E */
};

/* TBCTL fields. */
const uint16_t kTbctlCtrmodeUp = 0x0000u;       /* bits 1:0 = 00 up-count */
const uint16_t kTbctlPhsen = 0x0004u;           /* bit 2 */
const uint16_t kTbctlPrdldImmediate = 0x0008u;  /* bit 3 (0 = shadow) */
const uint16_t kTbctlSyncoselDisable = 0x0030u; /* bits 5:4 = 11 */
const unsigned kTbctlHspclkdivShift = 7u;       /* bits 9:7 */
const unsigned kTbctlClkdivShift = 10u;         /* bits 12:10 */
const uint16_t kTbctlFreeRun = 0xC000u; /* bits 15:14 FREE_SOFT = 11: run on emulation halt */
/* CMPCTL fields: LOADAMODE bits 1:0 (00 = load at CTR = 0), SHDWAMODE bit 4 (0 = shadow). */
const uint16_t kCmpctlLoadAZero = 0x0000u;
const uint16_t kCmpctlShadowA = 0x0000u;
/* AQCTLA fields: ZRO bits 1:0, PRD 3:2, CAU 5:4, CAD 7:6; action 01 clear, 10 set. */
const uint16_t kAqZroSet = 0x0002u;
const uint16_t kAqCauClear = 0x0010u;

/* SCI module (SPRUFZ5 table 10; SCI-A 0x7050, SCI-B 0x7750, SCI-C 0x7770). */
struct SciRegs {
  Reg16 SCICCR;   /* 0x0 communications control */
  Reg16 SCICTL1;  /* 0x1 control 1 */
  Reg16 SCIHBAUD; /* 0x2 baud rate high byte */
  Reg16 SCILBAUD; /* 0x3 baud rate low byte */
  Reg16 SCICTL2;  /* 0x4 control 2 */
  Reg16 SCIRXST;  /* 0x5 receive status */
  Reg16 SCIRXEMU; /* 0x6 */
  Reg16 SCIRXBUF; /* 0x7 receive data (FIFO: bit 15 frame error, bit 14 parity error) */
  Reg16 rsvd1;    /* 0x8 */
  Reg16 SCITXBUF; /* 0x9 transmit data */
  Reg16 SCIFFTX;  /* 0xA FIFO transmit */
  Reg16 SCIFFRX;  /* 0xB FIFO receive */
  Reg16 SCIFFCT;  /* 0xC FIFO control */
  Reg16 rsvd2;    /* 0xD */
  Reg16 rsvd3;    /* 0xE */
  Reg16 SCIPRI;   /* 0xF priority */
};

const uint16_t kSciccr8N1 = 0x0007u;          /* SCICHAR = 111 (8 bits), 1 stop, no parity */
const uint16_t kScictl1RxTxEnable = 0x0003u;  /* RXENA | TXENA */
const uint16_t kScictl1SwReset = 0x0020u;     /* SWRESET: 1 = out of reset */
const uint16_t kScictl2TxEmpty = 0x0040u;     /* SCICTL2.TXEMPTY: shift register and buffer empty */
const uint16_t kSciffTxEnable = 0xE040u;      /* SCIRST | SCIFFENA | TXFIFOXRESET | TXFFINTCLR */
const uint16_t kSciffRxEnable = 0x2061u;      /* RXFIFORESET | RXFFINTCLR | RXFFIENA | RXFFIL = 1 */
const uint16_t kSciffRxFifoReset = 0x2000u;   /* RXFIFORESET */
const uint16_t kSciffOverflowClear = 0x4000u; /* RXFFOVRCLR */
const uint16_t kSciffIntClear = 0x0040u;      /* RXFFINTCLR / TXFFINTCLR */
const unsigned kSciffStatusShift = 8u;        /* TXFFST / RXFFST bits 12:8 */
const uint16_t kSciffStatusMask = 0x1F00u;
const uint16_t kSciFifoDepth = 16u;
const uint16_t kSciRxbufErrors = 0xC000u; /* SCIFFFE | SCIFFPE */

/* CPU timer (SPRUFB0 section 1.4.1; timer 0 at 0x0C00, 1 at 0x0C08, 2 at 0x0C10). */
struct CpuTimerRegs {
  Reg32 TIM;   /* 0x0-0x1 counter (counts down) */
  Reg32 PRD;   /* 0x2-0x3 period */
  Reg16 TCR;   /* 0x4 control */
  Reg16 rsvd1; /* 0x5 */
  Reg16 TPR;   /* 0x6 prescale low: TDDR bits 7:0 */
  Reg16 TPRH;  /* 0x7 prescale high: TDDRH bits 7:0 */
};
const uint16_t kTcrStop = 0x0010u;   /* TSS */
const uint16_t kTcrReload = 0x0020u; /* TRB */
const uint16_t kTcrFree = 0x0800u;   /* FREE: keep counting on emulation halt */

/* Peripheral clock enables (SysCtrlRegs at 0x7010: PCLKCR0 at +0xC, PCLKCR1 at +0xD,
 * PCLKCR3 at +0x10). */
struct SysCtrlRegs {
  Reg16 rsvd0[10]; /* 0x7010.. */
  Reg16 HISPCP;    /* 0x701A */
  Reg16 LOSPCP;    /* 0x701B low-speed prescaler: LSPCLK = SYSCLKOUT / (2 * LSPCLK) */
  Reg16 PCLKCR0;   /* 0x701C */
  Reg16 PCLKCR1;   /* 0x701D */
  Reg16 rsvd1[2];  /* 0x701E.. */
  Reg16 PCLKCR3;   /* 0x7020 */
};
const uint16_t kPclkcr0TbclkSync = 0x0004u;      /* TBCLKSYNC: start all ePWM time bases */
const uint16_t kPclkcr0SciaEnclk = 0x0400u;      /* bit 10 */
const uint16_t kPclkcr0ScibEnclk = 0x0800u;      /* bit 11 */
const uint16_t kPclkcr0ScicEnclk = 0x0020u;      /* bit 5 */
const uint16_t kPclkcr1Epwm1Enclk = 0x0001u;     /* bit 0 */
const uint16_t kPclkcr3CpuTimer1Enclk = 0x0200u; /* bit 9 */

/* GPIO mux (GpioCtrlRegs at 0x6F80; 32-bit registers). */
struct GpioCtrlRegs {
  Reg32 GPACTRL;  /* 0x6F80 */
  Reg32 GPAQSEL1; /* 0x6F82 */
  Reg32 GPAQSEL2; /* 0x6F84 */
  Reg32 GPAMUX1;  /* 0x6F86 GPIO0..15, 2 bits each */
  Reg32 GPAMUX2;  /* 0x6F88 GPIO16..31 */
  Reg32 GPADIR;   /* 0x6F8A */
  Reg32 GPAPUD;   /* 0x6F8C */
  Reg32 rsvd1;    /* 0x6F8E */
  Reg32 GPBCTRL;  /* 0x6F90 */
  Reg32 GPBQSEL1; /* 0x6F92 */
  Reg32 GPBQSEL2; /* 0x6F94 */
  Reg32 GPBMUX1;  /* 0x6F96 GPIO32..47 */
  Reg32 GPBMUX2;  /* 0x6F98 GPIO48..63 */
};

/* Base addresses (word addresses). */
const uintptr_t kEpwm1Base = 0x6800u;
const uintptr_t kSciaBase = 0x7050u;
const uintptr_t kScibBase = 0x7750u;
const uintptr_t kScicBase = 0x7770u;
const uintptr_t kCpuTimer0Base = 0x0C00u;
const uintptr_t kCpuTimer1Base = 0x0C08u;
const uintptr_t kSysCtrlBase = 0x7010u;
const uintptr_t kGpioCtrlBase = 0x6F80u;

inline EpwmRegs& epwm1() {
  return *reinterpret_cast<EpwmRegs*>(kEpwm1Base);
}
inline SciRegs& scib() {
  return *reinterpret_cast<SciRegs*>(kScibBase);
}
inline SciRegs& scic() {
  return *reinterpret_cast<SciRegs*>(kScicBase);
}
inline CpuTimerRegs& cpu_timer1() {
  return *reinterpret_cast<CpuTimerRegs*>(kCpuTimer1Base);
}
inline SysCtrlRegs& sys_ctrl() {
  return *reinterpret_cast<SysCtrlRegs*>(kSysCtrlBase);
}
inline GpioCtrlRegs& gpio_ctrl() {
  return *reinterpret_cast<GpioCtrlRegs*>(kGpioCtrlBase);
}

}  // namespace f28335
}  // namespace pasillo

#if __cplusplus >= 201103L
/* The layouts above, checked against the documented word offsets. */
#define PASILLO_WORD_OFFSET(type, field) (offsetof(type, field) / sizeof(uint16_t))
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::EpwmRegs, TBPRD) == 0x05, "TBPRD");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::EpwmRegs, CMPCTL) == 0x07, "CMPCTL");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::EpwmRegs, CMPA) == 0x09, "CMPA");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::EpwmRegs, AQCTLA) == 0x0B, "AQCTLA");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::EpwmRegs, PCCTL) == 0x1E, "PCCTL");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SciRegs, SCIRXBUF) == 0x7, "SCIRXBUF");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SciRegs, SCITXBUF) == 0x9, "SCITXBUF");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SciRegs, SCIFFRX) == 0xB, "SCIFFRX");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SciRegs, SCIPRI) == 0xF, "SCIPRI");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::CpuTimerRegs, TCR) == 0x4, "TCR");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::CpuTimerRegs, TPRH) == 0x7, "TPRH");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SysCtrlRegs, PCLKCR0) == 0xC, "PCLKCR0");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::SysCtrlRegs, PCLKCR3) == 0x10, "PCLKCR3");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::GpioCtrlRegs, GPAMUX2) == 0x8, "GPAMUX2");
static_assert(PASILLO_WORD_OFFSET(pasillo::f28335::GpioCtrlRegs, GPBMUX2) == 0x18, "GPBMUX2");
#undef PASILLO_WORD_OFFSET
#endif

#endif  // PASILLO_FIRMWARE_PORT_F28335_F28335_REGS_HPP
