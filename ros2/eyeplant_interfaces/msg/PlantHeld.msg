string<=20 plant_hash
float64 surrogate  # 1: loaded; 0..1: training, this far; -1: not loaded
