/* The SYS/BIOS calls the port uses. With TI's SYS/BIOS headers (a CCS
 * project, xdc/ and ti/ on the include path) they come from there; for the
 * test suite's compile check (PASILLO_F28335_COMPILE_CHECK) this file
 * declares the same C API (SPRUEX3 SYS/BIOS User's Guide), nothing more. */
#ifndef PASILLO_FIRMWARE_PORT_F28335_BIOS_SHIM_HPP
#define PASILLO_FIRMWARE_PORT_F28335_BIOS_SHIM_HPP

#if !defined(PASILLO_F28335_COMPILE_CHECK)
#include <ti/sysbios/BIOS.h>
#include <ti/sysbios/gates/GateMutexPri.h>
#include <ti/sysbios/hal/Hwi.h>
#include <ti/sysbios/knl/Clock.h>
#include <ti/sysbios/knl/Semaphore.h>
#include <ti/sysbios/knl/Task.h>
#include <xdc/std.h>
#else
#include <stddef.h>
#include <stdint.h>

extern "C" {
typedef void Void;
typedef int Int;
typedef unsigned int UInt;
typedef unsigned short Bool;
typedef uintptr_t UArg;
typedef intptr_t IArg;
typedef struct Error_Block Error_Block;
#define BIOS_WAIT_FOREVER (~(UInt)0)

typedef struct Task_Struct* Task_Handle;
typedef Void (*Task_FuncPtr)(UArg, UArg);
typedef struct Task_Params {
  Int priority;
  size_t stackSize;
  UArg arg0;
  UArg arg1;
} Task_Params;
void Task_Params_init(Task_Params* params);
Task_Handle Task_create(Task_FuncPtr fxn, const Task_Params* params, Error_Block* eb);

typedef struct Semaphore_Struct* Semaphore_Handle;
typedef struct Semaphore_Params {
  int mode;
} Semaphore_Params;
Semaphore_Handle Semaphore_create(Int count, const Semaphore_Params* params, Error_Block* eb);
Bool Semaphore_pend(Semaphore_Handle handle, UInt timeout);
Void Semaphore_post(Semaphore_Handle handle);

typedef struct Clock_Struct* Clock_Handle;
typedef Void (*Clock_FuncPtr)(UArg);
typedef struct Clock_Params {
  UInt period;
  Bool startFlag;
  UArg arg;
} Clock_Params;
void Clock_Params_init(Clock_Params* params);
Clock_Handle Clock_create(Clock_FuncPtr fxn, UInt timeout, const Clock_Params* params,
                          Error_Block* eb);

typedef struct GateMutexPri_Struct* GateMutexPri_Handle;
GateMutexPri_Handle GateMutexPri_create(const void* params, Error_Block* eb);
IArg GateMutexPri_enter(GateMutexPri_Handle handle);
Void GateMutexPri_leave(GateMutexPri_Handle handle, IArg key);

typedef struct Hwi_Struct* Hwi_Handle;
typedef Void (*Hwi_FuncPtr)(UArg);
typedef struct Hwi_Params {
  UArg arg;
} Hwi_Params;
void Hwi_Params_init(Hwi_Params* params);
Hwi_Handle Hwi_create(Int intNum, Hwi_FuncPtr fxn, const Hwi_Params* params, Error_Block* eb);

Void BIOS_start(void);
}
#endif

/* PIE interrupt numbers as SYS/BIOS counts them on the C28x: 32 + 8 * (group - 1) + (int - 1). */
#define PASILLO_INT_SCIRXINTB (32 + 8 * 8 + 2) /* PIE group 9, INT3 */
#define PASILLO_INT_SCIRXINTC (32 + 8 * 7 + 4) /* PIE group 8, INT5 */

#endif /* PASILLO_FIRMWARE_PORT_F28335_BIOS_SHIM_HPP */
