<?xml version="1.0"?>
<robit name="x"><link name="a"/></robit>
