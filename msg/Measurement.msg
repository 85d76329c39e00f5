# A measured quantity (SI units) with its standard deviation.
bool known
float64 value
float64 stddev
