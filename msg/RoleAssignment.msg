string role_instance
string object_id
