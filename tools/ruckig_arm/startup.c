/* Bare-metal start for QEMU's mps2 boards: the vector table at 0, .data copied and .bss
   zeroed, the FPU enabled, static constructors, main, then a semihosting exit. */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern int main(void);
extern void __libc_init_array(void);

__attribute__((noreturn)) static void semihost_exit(int code) {
    /* SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit (0x20026) */
    register int r0 __asm__("r0") = 0x18;
    register int r1 __asm__("r1") = code == 0 ? 0x20026 : 0x20023;
    __asm__ volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
    for (;;) {}
}

void Reset_Handler(void) {
    uint32_t *s = &_sidata, *d = &_sdata;
    while (d < &_edata) *d++ = *s++;
    for (d = &_sbss; d < &_ebss;) *d++ = 0;
    *(volatile uint32_t *)0xE000ED88 |= 0xFu << 20; /* CPACR: CP10, CP11 full access */
    __asm__ volatile("dsb\n isb");
    __libc_init_array();
    semihost_exit(main());
}

static void Fault_Handler(void) { semihost_exit(1); }

void _exit(int code) { semihost_exit(code); }

/* No shared objects here: the handle the C++ ABI registers destructors against. */
void *__dso_handle = 0;

/* crti/crtn are not linked (-nostartfiles): __libc_init_array calls these. */
void _init(void) {}
void _fini(void) {}

__attribute__((section(".vectors"), used)) const void *const vectors[16] = {
    &_estack, (const void *)Reset_Handler, (const void *)Fault_Handler, (const void *)Fault_Handler,
    (const void *)Fault_Handler, (const void *)Fault_Handler, (const void *)Fault_Handler,
};
