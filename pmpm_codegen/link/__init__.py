"""The serial link between the host and the valve board (processor in the loop, a rig PC).

protocol.py   framing (COBS + CRC-16/CCITT-FALSE) and the versioned message set; the C side is the
              generated firmware/pmpm_link.c (templates/firmware/pmpm_link.c.j2)
transport.py  byte transports: a TCP socket (QEMU's serial) and a serial port (pyserial, a real board),
              and the host's session (handshake, one exchange per sample, retries, timeouts)
pil.py        `pmpm-codegen pil`: the firmware under QEMU netduinoplus2 controls the simulator's plant
"""
