string predicate
string subject
string object
