// The interrupt handlers the vector table (startup.cpp) names; main.cpp
// defines them over the port's drivers.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_VECTORS_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_VECTORS_HPP

extern "C" {
void uart0_rx_isr();  ///< link UART (to the gateway), line 0
void uart0_tx_isr();  ///< line 1
void uart1_rx_isr();  ///< laser UART (to the URG), line 2
void uart1_tx_isr();  ///< line 3
void uart2_rx_isr();  ///< debug UART (pulse reports, instruction counts), line 4
void uart2_tx_isr();  ///< line 5
void timer0_isr();    ///< 1 ms tick, line 8
}

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_VECTORS_HPP
