# All detections of one camera frame. Published for every frame, also when it
# is empty (a frame without detections is information, too).
# header.stamp: capture time (sim time); header.frame_id: base_link (the frame
# of range, bearing and position).
Header header
TagDetection[] detections
