<?xml version="1.0"?>
<robot>
  <link name="base"/>
</robot>
