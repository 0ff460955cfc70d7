# A nav2-style map file: map_type is not one of the map_server keys the import uses.
image: room_p5.pgm
mode: trinary
resolution: 0.05
origin: [-0.25, -0.2, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
map_type: occupancy
