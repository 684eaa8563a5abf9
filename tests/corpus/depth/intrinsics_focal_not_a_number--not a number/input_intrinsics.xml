<?xml version="1.0"?>
<depth>
<focal_length_x>five hundred</focal_length_x>
<focal_length_y>525</focal_length_y>
<principal_point_x>3.5</principal_point_x>
<principal_point_y>2.5</principal_point_y>
<z_multiplication_factor>0.001</z_multiplication_factor>
</depth>
