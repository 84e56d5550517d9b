<?xml version="1.0"?>
<!-- the <link> is closed by </joint> -->
<robot name="bad">
  <link name="base">
  </joint>
</robot>
