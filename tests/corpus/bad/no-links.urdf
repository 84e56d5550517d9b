<?xml version="1.0"?>
<!-- a robot without any link -->
<robot name="empty">

</robot>
