#!/usr/bin/env python3
"""Writes the hand-made seed inputs of the fuzz targets into fuzz/seeds/NAME/ (run it again after
changing a format; the files are committed). Small, valid examples of each format, plus a few near
misses, so that libFuzzer starts from inputs that reach deep into each reader."""
import io
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, file, data):
    os.makedirs(os.path.join(HERE, name), exist_ok=True)
    with open(os.path.join(HERE, name, file), 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def nmea(body):
    checksum = 0
    for c in body.encode():
        checksum ^= c
    return '$%s*%02X\r\n' % (body, checksum)


write('nmea', 'gga_rmc.nmea',
      nmea('GPGGA,120000.00,2824.1234,N,08145.6789,W,4,12,0.8,35.2,M,-28.1,M,1.0,0000') +
      nmea('GPRMC,120000.00,A,2824.1234,N,08145.6789,W,0.52,87.3,150326,,,D') +
      nmea('GPGGA,120000.20,2824.1235,N,08145.6790,W,5,9,1.2,35.3,M,-28.1,M,,') +
      nmea('GNRMC,120000.20,A,2824.1235,N,08145.6790,W,0.51,87.1,150326,,,R'))
write('nmea', 'bad_checksum.nmea', '$GPGGA,120000.00,2824.1234,N,08145.6789,W,4,12,0.8,35.2,M,-28.1,M,,*00\n')

write('tum', 'poses.tum', '# t tx ty tz qx qy qz qw\n0.0 1 2 3 0 0 0 1\n0.2 1.1 2 3 0 0 0.0998334 0.9950042\n'
      '0.4 1.2 2.1 3 0.5 0.5 0.5 0.5\n')

# ladar/scans.csv (selector byte 0), camera/intrinsics.yaml (1) and truth/panorama.yaml (2).
write('recording', 'scans.csv', '\0t_s,scan,beam,angle_rad,range_m\n0,0,0,-1.5708,4.25\n0,0,1,-1.5533,4.3\n0.2,1,0,-1.5708,81\n')
write('recording', 'scans_elevation.csv', '\0t_s,scan,beam,angle_rad,range_m,elevation_rad\n0,0,0,0.1,7.5,-0.26\n')
write('recording', 'intrinsics.yaml', '\1width: 640\nheight: 480\nfx: 800.5\nfy: 801\ncx: 320\ncy: 240\nskew: 0\n'
      'distortion: [-0.2, 0.05, 0.001, -0.002, 0]  # k1 k2 p1 p2 k3\n')
write('recording', 'panorama.yaml', '\2projection: pushbroom\npx_per_m: 412.5\ndepth_m: 1.94\nx0_m: -0.6\ny0_m: -1.2\n'
      'width: 1649\nheight: 990\nworld_from_view:\n  tx: 2\n  ty: -1.5\n  tz: 1.2\n'
      '  qx: 0.5\n  qy: -0.5\n  qz: 0.5\n  qw: -0.5\n')


def png(width, height, color_type, bit_depth, pixel):
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
    row = b''.join(pixel(x, y) for y in range(height) for x in range(width))
    stride = width * channels * bit_depth // 8
    raw = b''.join(b'\0' + row[y * stride:(y + 1) * stride] for y in range(height))

    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, bit_depth, color_type, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))


write('png', 'rgb.png', png(4, 3, 2, 8, lambda x, y: bytes([x * 60, y * 80, 128])))
write('png', 'rgba.png', png(3, 2, 6, 8, lambda x, y: bytes([x * 80, y * 100, 7, 255 - x])))
write('png', 'gray16.png', png(2, 2, 0, 16, lambda x, y: struct.pack('>H', 1000 * x + 7 * y)))
write('png', 'gray.png', png(5, 1, 0, 8, lambda x, y: bytes([x * 50])))


def vlp16_packet(first_azimuth, microseconds):
    out = b''
    for block in range(12):
        out += b'\xff\xee' + struct.pack('<H', (first_azimuth + 20 * block) % 36000)
        for channel in range(32):
            distance = 0 if channel == 5 else 1500 + 37 * channel + block  # 2 mm units; 0 = no return
            out += struct.pack('<HB', distance, 40 + channel)
    return out + struct.pack('<I', microseconds) + b'\x37\x22'


def udp_record(seconds, micros, payload, port):
    udp = struct.pack('>HHHH', 2368, port, 8 + len(payload), 0) + payload
    ip = struct.pack('>BBHHHBBH4s4s', 0x45, 0, 20 + len(udp), 0, 0x4000, 64, 17, 0,
                     bytes([192, 168, 1, 201]), bytes([255, 255, 255, 255])) + udp
    frame = b'\xff' * 6 + b'\x60\x76\x88\x00\x00\x01' + b'\x08\x00' + ip
    return struct.pack('<IIII', seconds, micros, len(frame), len(frame)) + frame


header = struct.pack('<IHHiIII', 0xa1b2c3d4, 2, 4, 0, 0, 65535, 1)
write('pcap', 'vlp16.pcap', header + udp_record(1700000000, 100, vlp16_packet(35950, 1000), 2368) +
      udp_record(1700000000, 1427, vlp16_packet(40, 2327), 2368) +
      udp_record(1700000000, 2000, b'$GPRMC,000000,A,0,N,0,E,0,0,010100,,,A*6C' + b'\0' * 470, 8308))
write('pcap', 'empty.pcap', header)

# SICK LMS-200 rows: x mm, y mm, z m — straight down first, 8191 for no return.
lines = []
for scan, z in enumerate((0.0, 0.05, 0.10)):
    lines.append('0,-8191,%.2f' % z)
    lines.append('1500,-866,%.2f' % z)
    lines.append('1732,0,%.2f' % z)
    lines.append('0,8191,%.2f' % z)
write('sick_scans', 'row.csv', '\n'.join(lines) + '\n')

# Leica GPS1200+ track: hhmmss.ss, local time, easting, northing, altitude, time.
write('gnss_track', 'track.txt', '120000.00\t0.00\t300100.125\t4612000.250\t180.5\t43200.00\n'
      '120000.10\t0.10\t300100.225\t4612000.260\t180.5\t43200.10\n'
      '120000.20 0.20 300100.325 4612000.270 180.6 43200.20\n')

write('metrics', 'metrics.json', '{"schema": 1, "recon": {"eight_point": {"median_error_mm": 4.5, "status": "ok", '
      '"errors": [1.0, 2.5, null]}, "plucker": {"median_error_mm": 3.25}}, "tracking": {"counted": 12, '
      '"true": 12, "name": "a,b\\"c"}, "deep": {"a": {"b": {"c": [[1, 2], {"d": true}]}}}}\n')
