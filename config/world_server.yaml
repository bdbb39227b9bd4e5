# world_server_node parameters.
# world_file: path of the world YAML; relative paths are taken from the mptp
#             package's source directory. (string, no default: required)
world_file: config/worlds/office.yaml
# frame_id: frame of the published map and markers (REP-105). (string, default "map")
frame_id: map
