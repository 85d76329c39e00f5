# One predicate evaluation.
string SATISFIED=satisfied
string VIOLATED=violated
string UNKNOWN=unknown
string predicate
string[] objects
string result
float64 margin
string detail
