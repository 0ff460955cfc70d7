image: "corridor16.pgm"   # 16-bit binary PGM
resolution: 0.25
origin: [0, 0, 0]
mode: scale
negate: false
