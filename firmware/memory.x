/* A Cortex-M4F/M7F part with 1 MiB of flash and 128 KiB of RAM (the numbers only bound the
   link; the image is never flashed by CI). */
MEMORY
{
  FLASH : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
