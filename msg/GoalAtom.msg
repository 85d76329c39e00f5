# A goal atom of Gamma over role ids, role instance ids and constants.
string predicate
string[] args
