#!/usr/bin/env python3
"""Writes the seed corpora of the device and host-file fuzzers from the documented layouts
(docs/hardware.md, REFERENCE.md sections 3 and 4), not from our encoders:
tests/fuzz/corpus/{ati,mxt,omni,config,run_reader}. Run from the repository root."""
import binascii
import os
import struct

root = "tests/fuzz/corpus"


def write(name, filename, data):
    os.makedirs(f"{root}/{name}", exist_ok=True)
    with open(f"{root}/{name}/{filename}", "wb") as f:
        f.write(data)


# ATI: the board's start-up replies then gauge replies, as 11-byte records
# (u16 ID big-endian, u8 length, 8 data bytes).
def frame(op, payload):
    return struct.pack(">HB", 0x200 | op, len(payload)) + payload.ljust(8, b"\0")


ati = [frame(0x6, b"\x00"), frame(0x5, b"FT-SEED1"), frame(0xF, b"\x01\x00\x00\x07"),
       frame(0x8, b"\x02\x03"), frame(0x7, struct.pack(">II", 1000000, 1000000))]
for row in range(6):
    for part in range(3):
        cells = [1000.0 if 2 * part + k == row else 10.0 for k in range(2)]
        ati.append(frame(0x2 + part, struct.pack(">ff", *cells)))
for status in (0x0000, 0x8010, 0x4000):
    ati.append(frame(0x0, struct.pack(">Hhhh", status, 100, -200, 300)))
    ati.append(frame(0x1, struct.pack(">hhh", 50, -50, 7)))
write("ati", "startup_and_gauges", b"".join(ati))
write("ati", "gauges_only", b"".join(ati[-2:]))


# MXT: 196 bytes little-endian.
def mxt(command, send_type, recv_type, joints, ccount, recv1=0):
    b = bytearray(196)
    struct.pack_into("<HHH", b, 0, command, send_type, recv_type)
    struct.pack_into("<8f", b, 8, *(joints + [0.0] * (8 - len(joints))))
    struct.pack_into("<I", b, 60, ccount)
    struct.pack_into("<H", b, 64, recv1)
    return bytes(b)


write("mxt", "null_reply", mxt(0, 0, 2, [0.1, -0.2, 1.3, 0.0, 0.4, -0.5], 1))
write("mxt", "move_replies", mxt(1, 0, 2, [0.1, -0.2, 1.3, 0.0, 0.4, -0.5], 2, 8) +
      mxt(1, 0, 2, [0.11, -0.2, 1.3, 0.0, 0.4, -0.5], 3))
write("mxt", "move_command", mxt(1, 2, 2, [1.0, -0.5], 0x01020304, 8))


# Omni: CRC-16/CCITT-FALSE (binascii.crc_hqx with 0xFFFF) over the bytes before it.
def seal(body):
    return body + struct.pack("<H", binascii.crc_hqx(body, 0xFFFF))


stylus = struct.pack("<IHHIQ3f4fH", 0x314E4D4F, 1, 1, 5, 2 + (1 << 32), 0.25, -1.0, 0.0,
                     1.0, 0.0, 0.0, 0.0, 0)
write("omni", "stylus", seal(stylus))
force = struct.pack("<IHHII3fH", 0x31464D4F, 1, 1, 9, 5, 0.0, 0.0, 1.5, 0)
write("omni", "force", seal(force))

# Configuration and run folders: small hand-written ones.
write("config", "explore", b'[explore]\nobject = "cylinder"\nseed = 3\n\n[model]\nsegments = 64\n')
write("config", "calibration", b"[calibration]\nvalid = true\ntool_mass_kg = 0.061\n"
      b"tool_com_mm = [0.0, 0.5, 49.0]\n")
write("run_reader", "summary", b'\0{"object": "bottle", "seed": 1, "at_mm": [450, 0], '
      b'"yaw_deg": 0}\n')
header = (b"timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,deformation_mm,stiffness_N_per_m,"
          b"plane,point_sigma_mm,status,surface_error_mm,shaft_touching\n")
write("run_reader", "contacts", b"\1" + header +
      b"7.123,417.56,-0.40,11.41,-0.997,0.043,0.063,1.52,0.69,2207.5,0,1.68,ok,0.065,0\n"
      b"7.217,417.58,-2.18,12.05,-0.9998,0.0183,-0.0055,1.38,0.63,2207.5,0,0.84,ok,0.0068,0\n")
