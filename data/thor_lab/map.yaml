# THÖR lab, Örebro (real motion-capture room), 0.05 m: thor1.png of the
# CLiFF-LHMP repository reduced 5 x 5 by min-pooling (any black pixel ->
# occupied), binarised to 0 (occupied) / 254 (free). The frame is the
# recording's (recording.csv), metres. Source and licence: README.md, LICENSE.
image: map.pgm
resolution: 0.05
origin: [-11.0, -10.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
