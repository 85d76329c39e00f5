# One grounded symbolic action, e.g. (pick robot cup_2 D1).
string action
string[] args
