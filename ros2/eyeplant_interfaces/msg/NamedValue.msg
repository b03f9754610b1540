# A cost term's weight or value, named as the cost table names it (`eyeplant costs`).
string<=24 name
float64 value
