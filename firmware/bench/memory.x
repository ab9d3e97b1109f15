/* QEMU's mps2-an386 and mps2-an500: the code in ZBT SSRAM1 at 0 (where the core fetches
   its vector table at reset), the data and the stack in ZBT SSRAM2/3 (4 MiB each in
   `info mtree` of QEMU 7.2 for both boards). */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4096K
  RAM   : ORIGIN = 0x20000000, LENGTH = 4096K
}
