"""Cortex-M4F support: startup code, linker script and the QEMU (mps2-an386) firmware test.

``python -m firmware`` (``make firmware-test``) builds and runs the generated test program of every
vessel in generated/ on an emulated Cortex-M4F; ``python -m firmware.sizes`` measures per-function
code and stack sizes and writes the tables of docs/firmware.md. See docs/firmware.md.
"""
