# Absolute motor angles, rad, order IR MR SR LR IO SO.
float64[6] u
