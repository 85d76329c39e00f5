# A named numeric parameter (predicate threshold override).
string name
float64 value
