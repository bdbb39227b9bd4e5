# Search statistics of one planning call.
int64 expanded
int64 generated
int64 attachment_calls
float64 attachment_seconds    # [s] spent in the motion module
float64 first_plan_seconds    # [s]; -1 if no plan
float64 total_seconds         # [s]
float64 peak_memory_mb
int64 loop_iterations         # petlon_loop: task-planning rounds; 0 for the attachment search
int64 motion_queries          # petlon_loop: motion plans of plan steps
