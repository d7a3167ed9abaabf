// The F28335 HAL: register accesses only, no policy.
#include "firmware/port/f28335/f28335_hal.hpp"

#include "firmware/port/f28335/c28x_compat.hpp"
#include "firmware/port/f28335/register_values.hpp"

namespace pasillo {
namespace f28335 {

bool Sci::init(uint32_t lspclk_hz, uint32_t baud) {
  SciBaud b;
  if (!sci_baud(lspclk_hz, baud, &b)) return false;
  lspclk_hz_ = lspclk_hz;
  regs_.SCICCR = kSciccr8N1;
  regs_.SCICTL1 = kScictl1RxTxEnable;  // held in reset (SWRESET = 0)
  regs_.SCICTL2 = 0u;
  regs_.SCIHBAUD = static_cast<uint16_t>(b.brr >> 8);
  regs_.SCILBAUD = static_cast<uint16_t>(b.brr & 0xFFu);
  regs_.SCIFFTX = kSciffTxEnable;
  regs_.SCIFFRX = kSciffRxEnable;
  regs_.SCIFFCT = 0u;
  regs_.SCICTL1 = static_cast<uint16_t>(kScictl1RxTxEnable | kScictl1SwReset);
  return true;
}

bool Sci::set_baud(uint32_t baud) {
  SciBaud b;
  if (!sci_baud(lspclk_hz_, baud, &b)) return false;
  while ((regs_.SCIFFTX & kSciffStatusMask) != 0u || (regs_.SCICTL2 & kScictl2TxEmpty) == 0u) {
  }
  regs_.SCIHBAUD = static_cast<uint16_t>(b.brr >> 8);
  regs_.SCILBAUD = static_cast<uint16_t>(b.brr & 0xFFu);
  return true;
}

void Sci::on_receive_interrupt() {
  while ((regs_.SCIFFRX & kSciffStatusMask) != 0u) {
    const uint16_t word = regs_.SCIRXBUF;
    if ((word & kSciRxbufErrors) != 0u) {
      errors_ = errors_ + 1u;
      continue;
    }
    const uint16_t next = static_cast<uint16_t>((head_ + 1u) & (kSciRingSize - 1u));
    if (next == tail_) {
      overruns_ = overruns_ + 1u;
      continue;
    }
    ring_[head_] = static_cast<uint8_t>(word & 0xFFu);
    head_ = next;
  }
  if ((regs_.SCIFFRX & 0x8000u) != 0u) {  // RXFFOVF
    overruns_ = overruns_ + 1u;
    regs_.SCIFFRX = static_cast<uint16_t>(regs_.SCIFFRX | kSciffOverflowClear);
  }
  regs_.SCIFFRX = static_cast<uint16_t>(regs_.SCIFFRX | kSciffIntClear);
}

size_t Sci::read(uint8_t* out, size_t capacity) {
  size_t n = 0u;
  while (n < capacity && tail_ != head_) {
    out[n++] = ring_[tail_];
    tail_ = static_cast<uint16_t>((tail_ + 1u) & (kSciRingSize - 1u));
  }
  return n;
}

size_t Sci::write(const uint8_t* data, size_t n) {
  size_t i = 0u;
  while (i < n && ((regs_.SCIFFTX & kSciffStatusMask) >> kSciffStatusShift) < kSciFifoDepth) {
    regs_.SCITXBUF = static_cast<uint16_t>(data[i] & 0xFFu);
    ++i;
  }
  return i;
}

void Epwm::configure(const firmware::hal::EpwmSetup& setup) {
  const EpwmRegisterValues v = epwm_register_values(setup);
  regs_.TBCTL = static_cast<uint16_t>(v.tbctl | kTbctlPrdldImmediate);  // load TBPRD now
  regs_.TBPRD = v.tbprd;
  regs_.TBPHS = 0u;
  regs_.TBCTR = 0u;
  regs_.TBCTL = v.tbctl;  // then shadowed
  regs_.CMPCTL = v.cmpctl;
  regs_.CMPA = v.cmpa;
  regs_.AQCTLA = v.aqctla;
}

void Epwm::set_compare_a(uint16_t cmpa) {
  regs_.CMPA = cmpa;  // shadow register: takes effect at the next CTR = 0
}

void TimerClock::init(uint32_t sysclkout_hz) {
  const uint32_t prescale = sysclkout_hz / 1000000u - 1u;
  regs_.TCR = kTcrStop;
  regs_.PRD = 0xFFFFFFFFu;
  regs_.TPR = static_cast<uint16_t>(prescale & 0xFFu);
  regs_.TPRH = static_cast<uint16_t>((prescale >> 8) & 0xFFu);
  regs_.TCR = static_cast<uint16_t>(kTcrReload | kTcrFree);  // reload and run
}

uint64_t TimerClock::now_us64() {
  const uint32_t elapsed = 0xFFFFFFFFu - regs_.TIM;  // counts down from PRD
  if (elapsed < last_) high_ = high_ + 1u;           // called far more often than every 71 min
  last_ = elapsed;
  return (static_cast<uint64_t>(high_) << 32) | elapsed;
}

uint32_t TimerClock::now_us() {
  return static_cast<uint32_t>(now_us64() & 0xFFFFFFFFu);
}

uint32_t TimerClock::now_ms() {
  return static_cast<uint32_t>((now_us64() / 1000u) & 0xFFFFFFFFu);
}

void init_board() {
  SysCtrlRegs& sys = sys_ctrl();
  GpioCtrlRegs& gpio = gpio_ctrl();
  PASILLO_EALLOW;
  sys.PCLKCR0 = static_cast<uint16_t>((sys.PCLKCR0 & ~kPclkcr0TbclkSync) | kPclkcr0ScibEnclk |
                                      kPclkcr0ScicEnclk);
  sys.PCLKCR1 = static_cast<uint16_t>(sys.PCLKCR1 | kPclkcr1Epwm1Enclk);
  sys.PCLKCR3 = static_cast<uint16_t>(sys.PCLKCR3 | kPclkcr3CpuTimer1Enclk);
  gpio.GPAMUX1 = (gpio.GPAMUX1 & ~0x00000003u) | 0x00000001u;  // GPIO0 = EPWM1A
  gpio.GPAMUX2 = (gpio.GPAMUX2 & ~0x000000F0u) | 0x000000A0u;  // GPIO18/19 = SCITXDB/SCIRXDB
  gpio.GPBMUX2 = (gpio.GPBMUX2 & ~0xF0000000u) | 0x50000000u;  // GPIO62/63 = SCIRXDC/SCITXDC
  PASILLO_EDIS;
}

void start_time_bases() {
  SysCtrlRegs& sys = sys_ctrl();
  PASILLO_EALLOW;
  sys.PCLKCR0 = static_cast<uint16_t>(sys.PCLKCR0 | kPclkcr0TbclkSync);
  PASILLO_EDIS;
}

}  // namespace f28335
}  // namespace pasillo
