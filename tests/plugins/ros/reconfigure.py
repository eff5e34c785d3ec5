#!/usr/bin/python3
"""dynamic_reconfigure's own Python client against a node: prints the parameters it describes
(name, type, whether a list of choices), then sets NAME to VALUE and prints what the node says
it has afterwards.   reconfigure.py NODE NAME VALUE"""
import sys

import dynamic_reconfigure.client
import rospy

node, name, value = sys.argv[1], sys.argv[2], sys.argv[3]
rospy.init_node("reconfigure_test", anonymous=True, disable_signals=True)
client = dynamic_reconfigure.client.Client(node, timeout=20)
for d in client.get_parameter_descriptions():
    print("described %s %s%s" % (d["name"], d["type"], " choices" if "enum" in d.get("edit_method", "") else ""))
kind = {"int": int, "double": float, "bool": lambda s: s == "true", "str": str}
types = {d["name"]: d["type"] for d in client.get_parameter_descriptions()}
result = client.update_configuration({name: kind[types[name]](value)})
print("now %s %s" % (name, result[name]))
