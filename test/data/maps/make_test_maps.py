#!/usr/bin/env python3
"""Writes the small test maps in this folder (run from anywhere; the files are committed).

Each file is named for what it contains or what is wrong with it. PNGs are written by hand
(zlib + CRC) so no imaging library is needed and every byte is known."""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def put(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode, newline="" if mode == "w" else None) as f:
        f.write(data)


def png(width, height, color_type, bit_depth, rows, palette=None, trns=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0))
    if palette:
        out += chunk(b"PLTE", b"".join(bytes(c) for c in palette))
    if trns:
        out += chunk(b"tRNS", bytes(trns))
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


# --- thesis grids
put("thesis_readme.txt", "0 0 0 0\n0 0 1 1\n0 0 1 1\n0 0 0 0\n")
put("thesis_crlf_tabs_no_final_newline.txt", "0\t1 0  \r\n1\t0\t0\t\r\n0 0 1")
put("thesis_blank_trailing_lines.txt", "1 0\n0 0\n\n  \n\n")
put("thesis_empty.txt", "")
put("thesis_ragged_rows.txt", "0 0 0\n0 0 0\n0 0\n")
put("thesis_value_2.txt", "0 0\n0 2\n")
put("thesis_value_x.txt", "0 0\n0 0\nx 0\n")
put("thesis_blank_line_between_rows.txt", "0 0\n\n0 0\n")

# --- Moving AI
put("movingai_small.map", "type octile\nheight 3\nwidth 4\nmap\n.@GS\nTOW.\n....\n")
put("movingai_crlf_no_final_newline.map", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\n..T")
put("movingai_missing_header.map", "..@\n...\n")
put("movingai_garbled_height.map", "type octile\nhieght 2\nwidth 2\nmap\n..\n..\n")
put("movingai_bad_width_number.map", "type octile\nheight 2\nwidth two\nmap\n..\n..\n")
put("movingai_unsupported_type.map", "type hex\nheight 2\nwidth 2\nmap\n..\n..\n")
put("movingai_missing_map_line.map", "type octile\nheight 2\nwidth 2\n..\n..\n")
put("movingai_header_only.map", "type octile\nheight 2\nwidth 2\n")
put("movingai_too_few_rows.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n")
put("movingai_too_many_rows.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n..\n")
put("movingai_row_length.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
put("movingai_unknown_character.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n")
put("movingai_absurd_size.map", "type octile\nheight 100000\nwidth 100000\nmap\n.\n")
put("movingai_zero_width.map", "type octile\nheight 2\nwidth 0\nmap\n\n\n")

# --- map_server: images
# 3 wide x 2 high. Values: 254 free, 0 blocked, 205 unknown (occ 0.19608 >= free_thresh 0.196 -> blocked),
# 206 free (occ 0.19216), 100 unknown (occ 0.608 -> blocked), 255 free.
P5_PIXELS = bytes([254, 0, 205, 206, 100, 255])
put("server_p5.pgm", b"P5\n# made by make_test_maps.py\n3 2\n255\n" + P5_PIXELS)
put("server_p2.pgm", "P2\n# maxval 15: 15 -> 255, 0 -> 0, 14 -> 238, 7 -> 119\n3 2\n15\n15 0 14\n7 15\n0\n")
put("server_p5_16bit.pgm", b"P5 3 1 65535\n" + struct.pack(">HHH", 65535, 0, 65000))
put("server_bad_header.pgm", "P5\n3 x\n255\n")
put("server_bad_maxval.pgm", b"P5\n3 2\n0\n" + P5_PIXELS)
put("server_truncated_p5.pgm", b"P5\n3 2\n255\n" + P5_PIXELS[:4])
put("server_p2_value_over_maxval.pgm", "P2\n2 2\n15\n0 15\n16 0\n")
put("server_p2_truncated.pgm", "P2\n2 2\n255\n0 255\n0\n")
put("server_random_bytes.pgm", bytes((i * 73 + 41) % 256 for i in range(200)))
# PNGs, all 2 wide x 2 high unless said otherwise.
put("server_gray.png", png(2, 2, 0, 8, [[255, 0], [206, 100]]))  # free, blocked / free, unknown
put("server_gray16.png", png(2, 1, 0, 16, [[0xFF, 0xFF, 0x00, 0x10]]))  # high bytes 255 (free), 0 (blocked)
put("server_gray_alpha.png", png(2, 1, 4, 8, [[255, 0, 0, 255]]))  # white transparent: free; black: blocked
put("server_rgb.png", png(2, 2, 2, 8, [[255, 255, 255, 0, 0, 0], [255, 0, 0, 200, 255, 255]]))
#   (255,255,255) free; black blocked; (255,0,0) avg 85 occ .667 blocked; (200,255,255) avg 236 free
put("server_rgba.png", png(2, 1, 6, 8, [[255, 255, 255, 0, 0, 0, 0, 255]]))  # transparent white: free
put("server_palette.png", png(2, 1, 3, 8, [[1, 0]], palette=[(0, 0, 0), (255, 255, 255)]))  # free, blocked
put("server_gray_1bit.png", png(8, 1, 0, 1, [[0b10110000]]))  # free blocked free free blocked x4
# Adam7-interlaced 2x2 gray [[255, 0], [206, 100]]: pass 1 holds (0,0), pass 6 (0,1), pass 7 row 1.
adam7 = bytearray(png(2, 2, 0, 8, [[255], [0], [206, 100]]))
adam7[28] = 1  # IHDR interlace method byte
crc = zlib.crc32(bytes(adam7[12:29])) & 0xFFFFFFFF
adam7[29:33] = struct.pack(">I", crc)
put("server_gray_interlaced.png", bytes(adam7))
put("server_truncated.png", png(2, 2, 0, 8, [[255, 0], [206, 100]])[:40])
put("server_random_bytes.png", b"\x89PNG\r\n\x1a\n" + bytes((i * 91 + 7) % 256 for i in range(120)))
bad_crc = bytearray(png(2, 2, 0, 8, [[255, 0], [206, 100]]))
bad_crc[29] ^= 0xFF  # inside the IHDR CRC
put("server_bad_crc.png", bytes(bad_crc))


def yaml(name, image="server_p5.pgm", resolution="0.05", origin="[-1.5, 2.25, 0.0]", occupied="0.65",
         free="0.196", negate="0", extra="", drop=()):
    keys = [("image", image), ("resolution", resolution), ("origin", origin), ("negate", negate),
            ("occupied_thresh", occupied), ("free_thresh", free)]
    text = "".join("%s: %s\n" % (k, v) for k, v in keys if k not in drop)
    put(name, text + extra)


put("server_p5.yaml",
    "# map_server map\nimage: \"server_p5.pgm\"   # quoted, with a comment\nresolution: 0.05\n"
    "origin: [-1.5, 2.25, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
    "unknown_key: ignored\n")
yaml("server_negate.yaml", negate="1")
yaml("server_p2.yaml", image="server_p2.pgm", resolution="1", origin="[0, 0, 0]")
yaml("server_p5_16bit.yaml", image="server_p5_16bit.pgm", extra="mode: scale\n")
for n in ["gray", "gray_interlaced", "gray16", "gray_alpha", "rgb", "rgba", "palette", "gray_1bit"]:
    yaml("server_%s.yaml" % n, image="server_%s.png" % n, resolution="0.5", origin="[0, 0, 0]",
         extra="mode: raw\n" if n == "rgb" else "")
yaml("server_missing_image_key.yaml", drop=("image",))
yaml("server_missing_resolution.yaml", drop=("resolution",))
yaml("server_missing_occupied_thresh.yaml", drop=("occupied_thresh",))
yaml("server_bad_resolution.yaml", resolution="fast")
yaml("server_zero_resolution.yaml", resolution="0")
yaml("server_origin_not_list.yaml", origin="1.0")
yaml("server_origin_two_values.yaml", origin="[1.0, 2.0]")
yaml("server_origin_bad_number.yaml", origin="[1.0, y, 0]")
yaml("server_origin_yaw.yaml", origin="[0, 0, 0.5]")
yaml("server_occupied_thresh_above_1.yaml", occupied="1.5")
yaml("server_free_thresh_negative.yaml", free="-0.1")
yaml("server_free_not_below_occupied.yaml", occupied="0.5", free="0.5")
yaml("server_bad_negate.yaml", negate="maybe")
yaml("server_bad_mode.yaml", extra="mode: fancy\n")
yaml("server_duplicate_key.yaml", extra="resolution: 0.1\n")
yaml("server_nested.yaml", extra="params:\n  size: 3\n")
yaml("server_no_colon.yaml", extra="just some words\n")
yaml("server_unterminated_list.yaml", origin="[1.0, 2.0, 0")
yaml("server_unterminated_quote.yaml", image="\"server_p5.pgm")
yaml("server_missing_image_file.yaml", image="no_such_image.pgm")
yaml("server_image_bad_header.yaml", image="server_bad_header.pgm")
yaml("server_image_bad_maxval.yaml", image="server_bad_maxval.pgm")
yaml("server_image_truncated_p5.yaml", image="server_truncated_p5.pgm")
yaml("server_image_p2_over_maxval.yaml", image="server_p2_value_over_maxval.pgm")
yaml("server_image_p2_truncated.yaml", image="server_p2_truncated.pgm")
yaml("server_image_random_bytes.yaml", image="server_random_bytes.pgm")
yaml("server_image_truncated_png.yaml", image="server_truncated.png")
yaml("server_image_random_png.yaml", image="server_random_bytes.png")
yaml("server_image_bad_crc_png.yaml", image="server_bad_crc.png")
put("server_random_bytes.yaml", bytes((i * 57 + 13) % 256 for i in range(300)))

# --- adjacency graphs. The valid one is the 3x3 grid
#   0 0 1
#   0 0 0
#   1 1 1
# vertices in id order: v0 (0,0) v1 (0,1) v2 (1,0) v3 (1,1) v4 (1,2); edges 0-1 0-2 1-3 2-3 3-4.
ADJ = ["0 1 1 0 0", "1 0 0 1 0", "1 0 0 1 0", "0 1 1 0 1", "0 0 0 1 0"]
POS = ["0 0", "0 1", "1 0", "1 1", "1 2"]


def graph(name, adj=ADJ, pos=POS, header="size 3 3", eol="\n"):
    put(name + ".adj", eol.join(adj) + eol)
    if pos is not None:
        put(name + ".pos", eol.join(([header] if header else []) + pos) + eol)


graph("graph_small")
graph("graph_no_size_header_crlf", header=None, eol="\r\n")
put("graph_empty.adj", "")
put("graph_empty.pos", "size 1 1\n")
graph("graph_non_square", adj=["0 1 1 0 0", "1 0 0 1 0", "1 0 0 1", "0 1 1 0 1", "0 0 0 1 0"])
graph("graph_too_few_rows", adj=ADJ[:4])
graph("graph_bad_value", adj=["0 1 1 0 0", "1 0 0 1 0", "1 0 0 2 0", "0 1 1 0 1", "0 0 0 1 0"])
graph("graph_asymmetric", adj=["0 1 1 0 0", "1 0 0 1 0", "1 0 0 1 0", "0 1 1 0 1", "0 0 0 0 0"])
graph("graph_nonzero_diagonal", adj=["0 1 1 0 0", "1 1 0 1 0", "1 0 0 1 0", "0 1 1 0 1", "0 0 0 1 0"])
graph("graph_too_few_positions", pos=POS[:4])
graph("graph_too_many_positions", pos=POS + ["2 2"])
graph("graph_duplicate_position", pos=["0 0", "0 1", "1 0", "1 1", "0 1"])
graph("graph_negative_position", pos=["0 0", "0 1", "1 0", "1 1", "1 -2"])
graph("graph_position_outside_size", pos=POS, header="size 2 2")
graph("graph_bad_position", pos=["0 0", "0 1", "1 zero", "1 1", "1 2"])
graph("graph_garbled_size_header", header="size 3")
graph("graph_not_neighbours", adj=["0 1 1 0 1", "1 0 0 1 0", "1 0 0 1 0", "0 1 1 0 1", "1 0 0 1 0"])
graph("graph_missing_edge", adj=["0 1 0 0 0", "1 0 0 1 0", "0 0 0 1 0", "0 1 1 0 1", "0 0 0 1 0"])
graph("graph_missing_pos_file", pos=None)

# --- for the check-map reachability tests: two components of 2 cells (ids 0,3 and 2,5), obstacles 1 and 4
put("thesis_two_components.txt", "0 1 0\n0 1 0\n")
