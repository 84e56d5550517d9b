<?xml version="1.0"?>
<!-- a bare & in an attribute -->
<robot name="bad">
  <link name="base & arm"/>
</robot>
