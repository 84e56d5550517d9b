<?xml version="1.0"?>
<!-- a link without a name -->
<robot name="bad">
  <link name="base"></link>
  <link>
  </link>
</robot>
