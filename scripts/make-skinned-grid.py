#!/usr/bin/env python3
# A big skinned grid (N x N vertices, two joints, the upper half bending about a knee over 2 s), written to
# OUT_DIR/skinned-grid.gltf for timing the pose (scripts/bench-pose.sh). Usage: make-skinned-grid.py OUT_DIR [N]
import json, struct, math
import sys
out_dir = sys.argv[1]
N = int(sys.argv[2]) if len(sys.argv) > 2 else 400
pos, nrm, jnt, wgt, idx = [], [], [], [], []
for j in range(N):
    for i in range(N):
        x, y = i / (N - 1), 2.0 * j / (N - 1)
        pos += [x, y, 0.0]; nrm += [0, 0, 1.0]
        w = min(max(y - 0.5, 0.0), 1.0)
        jnt += [0, 1, 0, 0]; wgt += [1 - w, w, 0, 0]
for j in range(N - 1):
    for i in range(N - 1):
        a = j * N + i
        idx += [a, a + 1, a + N + 1, a, a + N + 1, a + N]
h = math.sqrt(0.5)
ibm = [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1,  1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-1,0,1]
times = [0.0, 1.0, 2.0]; rots = [0,0,0,1, h,0,0,h, 0,0,0,1]
blobs = [struct.pack('<%df' % len(pos), *pos), struct.pack('<%df' % len(nrm), *nrm), struct.pack('<%dB' % len(jnt), *jnt),
         struct.pack('<%df' % len(wgt), *wgt), struct.pack('<%dI' % len(idx), *idx), struct.pack('<32f', *ibm),
         struct.pack('<3f', *times), struct.pack('<12f', *rots)]
views, off, data = [], 0, b''
for b in blobs:
    views.append({'buffer': 0, 'byteOffset': off, 'byteLength': len(b)}); data += b; off += len(b)
    while len(data) % 4: data += b'\0'; off += 1
n = N * N
acc = [{'bufferView': 0, 'componentType': 5126, 'count': n, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 2, 0]},
       {'bufferView': 1, 'componentType': 5126, 'count': n, 'type': 'VEC3'},
       {'bufferView': 2, 'componentType': 5121, 'count': n, 'type': 'VEC4'},
       {'bufferView': 3, 'componentType': 5126, 'count': n, 'type': 'VEC4'},
       {'bufferView': 4, 'componentType': 5125, 'count': len(idx), 'type': 'SCALAR'},
       {'bufferView': 5, 'componentType': 5126, 'count': 2, 'type': 'MAT4'},
       {'bufferView': 6, 'componentType': 5126, 'count': 3, 'type': 'SCALAR', 'min': [0], 'max': [2]},
       {'bufferView': 7, 'componentType': 5126, 'count': 3, 'type': 'VEC4'}]
g = {'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0, 1]}],
     'nodes': [{'mesh': 0, 'skin': 0}, {'name': 'hip', 'children': [2]}, {'name': 'knee', 'translation': [0, 1, 0]}],
     'meshes': [{'primitives': [{'attributes': {'POSITION': 0, 'NORMAL': 1, 'JOINTS_0': 2, 'WEIGHTS_0': 3}, 'indices': 4}]}],
     'skins': [{'joints': [1, 2], 'inverseBindMatrices': 5}],
     'animations': [{'samplers': [{'input': 6, 'output': 7}], 'channels': [{'sampler': 0, 'target': {'node': 2, 'path': 'rotation'}}]}],
     'accessors': acc, 'bufferViews': views, 'buffers': [{'byteLength': len(data), 'uri': 'skinned-grid.bin'}]}
open(out_dir + '/skinned-grid.bin', 'wb').write(data)
json.dump(g, open(out_dir + '/skinned-grid.gltf', 'w'))
