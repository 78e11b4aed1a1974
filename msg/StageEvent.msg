# A stage fired: it begins to inflate at fired_s (sim time). Combined stages fire one event.
std_msgs/Header header   # stamp = fired_s
int32 stage_index        # 0-based index into the (possibly combined) schedule
float64 fired_s
float64 area_m2          # area at the end of this stage's inflation
float64 inflate_s
string trigger           # "time" or "dynamic_pressure_below"
