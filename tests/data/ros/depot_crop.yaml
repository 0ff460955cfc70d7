image: depot_crop.pgm
mode: trinary
resolution: 0.05
origin: [5.36, -3.48, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
