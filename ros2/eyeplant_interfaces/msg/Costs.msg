NamedValue[<=16] terms  # each term's value, unweighted
float64 total           # the weighted sum
