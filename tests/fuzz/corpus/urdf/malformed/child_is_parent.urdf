<?xml version="1.0"?>
<robot name="r">
<link name="a"/><joint name="j" type="revolute"><parent link="a"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="5"/></joint>
</robot>
