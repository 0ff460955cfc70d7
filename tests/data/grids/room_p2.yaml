image: room_p2.pgm
resolution: 0.1
origin: [1.0, 2.0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
