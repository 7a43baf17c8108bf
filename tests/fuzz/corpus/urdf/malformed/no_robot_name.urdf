<?xml version="1.0"?>
<robot><link name="a"/></robot>
