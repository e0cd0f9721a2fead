// Reading filtered radiance and opacity from the octree: node lookup from the root, trilinear between the 8
// nearest nodes of a level, linear between two levels (quadrilinear), and front-to-back cone marching.
// Readers get read-only blocks; the injection pass (SVOGI_OCTREE_WRITER) declares its own writable ones.
#ifndef SVOGI_OCTREE_WRITER
#define SVOGI_NO_CHILD
#endif
#include "../voxel/octree.glsl"

// Cost counters (SVOGI_COUNT, svogi bench --count): per-invocation tallies of what the trace does, by kind
// (kCountSteps ...). Without SVOGI_COUNT they compile to nothing.
#ifdef SVOGI_COUNT
uint gCount[kCountKinds];
#define SVOGI_TALLY(kind, n) gCount[kind] += uint(n)
#else
#define SVOGI_TALLY(kind, n)
#endif

#ifndef SVOGI_OCTREE_WRITER
layout(std430, binding = kSsboNodeChild) readonly buffer ChildBlockR { uint nodeChild[]; };
layout(std430, binding = kSsboNodeRadiance) readonly buffer RadianceBlockR { uint nodeRadiance[]; };
layout(std430, binding = kSsboTileData) readonly buffer TileDataBlockR { uint tileData[]; };
#endif
layout(std430, binding = kSsboTopMap) readonly buffer TopMapBlock { uint topMap[]; };

// The entry-side test (GiSettings::entrySide, below): compiled in or out by the program (the cone trace says;
// other readers, such as the injection's shadow rays, go without).
#ifndef SVOGI_ENTRY_SIDE
#define SVOGI_ENTRY_SIDE 0
#endif

// Each sample blends the two levels around the cone's width (GiSettings::levelBlend), or reads the nearest
// alone: compiled in by the cone trace; other readers blend.
#ifndef SVOGI_LEVEL_BLEND
#define SVOGI_LEVEL_BLEND 1
#endif

// Each cone's cross-section in four quadrants, each ending at its own wall (GiSettings::quadrantWalls):
// compiled in by the cone trace; other readers do not march cones.
#ifndef SVOGI_QUADRANT_WALLS
#define SVOGI_QUADRANT_WALLS 0
#endif

// Levels a look-up descends below the top map: the program that knows its tree's levels says how many
// (SVOGI_DESCENT_STEPS, levels - topMapLevel(levels)); else enough for every tree (kMaxDescentSteps).
#ifndef SVOGI_DESCENT_STEPS
#define SVOGI_DESCENT_STEPS 5
#endif

// The top map's word for position q of `level` at min(level, topMapLevel): the child tile of the node there,
// or kTopMapEmpty | the level of the deepest node on the way (shared/interop.h).
uint topMapWord(uvec3 q, uint level, out uint top) {
    SVOGI_TALLY(kCountDescents, 1);
    SVOGI_TALLY(kCountWords, 1);
    top = min(level, octree.topMapLevel);
    uvec3 t = q >> (level - top);
    return topMap[topMapOffset(top) + t.x + (t.y << top) + (t.z << (2u * top))];
}

// The node at `level` (below the top map's: the leaves and the level above them) that contains level-local
// coordinate q, or kInvalidNode when that space is empty; `reached`: the level of the deepest node on the way
// (the one without children). The top map's word gives the child tile of the node at topMapLevel, so the node
// one level below it costs no read; the levels further down are descended. The descent is written out
// rather than looped: llvmpipe gives all the loops of one shader invocation a single budget of 65535
// iterations and then quietly ends every loop, so descents inside the cone march would spend it and cut the
// later cones short (darker pixels with many or narrow cones). And llvmpipe runs every written-out step,
// needed or not, so there are only as many as the tree has levels below the map (the code a look-up runs,
// not the words it reads, is what it costs there: docs/performance.md).
#define SVOGI_DESCEND(i)                                                  \
    if (level >= top + i) {                                               \
        SVOGI_TALLY(kCountLevels, 1);                                     \
        SVOGI_TALLY(kCountWords, 1);                                      \
        tile = childTile(nodeChild[node]);                                \
        if (tile == 0u) return kInvalidNode;                              \
        node = tile * 8u + octantOf(q >> (level - top - i));              \
        reached = top + i;                                                \
    }
uint descend(uvec3 q, uint level, out uint reached) {
    uint top;
    uint tile = topMapWord(q, level, top);
    if ((tile & kTopMapEmpty) != 0u) {
        reached = tile & kTopMapReachedMask;
        return kInvalidNode;
    }
    uint node = tile * 8u + octantOf(q >> (level - top - 1u));
    reached = top + 1u;
#if SVOGI_DESCENT_STEPS >= 2
    SVOGI_DESCEND(2u)
#endif
#if SVOGI_DESCENT_STEPS >= 3
    SVOGI_DESCEND(3u)
#endif
#if SVOGI_DESCENT_STEPS >= 4
    SVOGI_DESCEND(4u)
#endif
#if SVOGI_DESCENT_STEPS >= 5
    SVOGI_DESCEND(5u)
#endif
    return node;
}
#undef SVOGI_DESCEND

// The child tile of the interior node at `level` that contains level-local coordinate c (0: no node, or one
// without children): at the top map's levels its word alone, below them a descent. Interior levels reach
// one level less deep than the leaves, so one step fewer is written out than in descend.
#define SVOGI_DESCEND_TILE(i)                                                        \
    if (level >= top + i) {                                                          \
        SVOGI_TALLY(kCountLevels, 1);                                                \
        SVOGI_TALLY(kCountWords, 1);                                                 \
        tile = childTile(nodeChild[tile * 8u + octantOf(q >> (level - top - i))]);   \
        if (tile == 0u) return 0u;                                                   \
    }
uint lookupTile(ivec3 c, uint level) {
    int n = 1 << level;
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) return 0u;
    uvec3 q = uvec3(c);
    uint top;
    uint tile = topMapWord(q, level, top);
    if ((tile & kTopMapEmpty) != 0u) return 0u;
#if SVOGI_DESCENT_STEPS >= 2
    SVOGI_DESCEND_TILE(1u)
#endif
#if SVOGI_DESCENT_STEPS >= 3
    SVOGI_DESCEND_TILE(2u)
#endif
#if SVOGI_DESCENT_STEPS >= 4
    SVOGI_DESCEND_TILE(3u)
#endif
#if SVOGI_DESCENT_STEPS >= 5
    SVOGI_DESCEND_TILE(4u)
#endif
    return tile;
}
#undef SVOGI_DESCEND_TILE

// The leaf or next-to-leaf node at c, or kInvalidNode when that space is empty.
uint lookupNode(ivec3 c, uint level) {
    int n = 1 << level;
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) return kInvalidNode;
    uint reached;
    return descend(uvec3(c), level, reached);
}

struct Sample {
    vec3 radiance;  // premultiplied by opacity
    float opacity;
};

// A node as seen by a ray travelling along `dir`: leaves are isotropic; interior nodes blend the radiance of
// their three facing directions by the squared components of the direction. Their opacity along `dir` is the
// largest of the three axis opacities, each scaled by how steeply the ray crosses that axis' slabs
// (|dir_axis| / max |dir|): a ray meets a wall it crosses whatever its angle, and a ray that runs along a
// floor does not. The squared-component blend of opacities made a wall seen at 45 degrees half transparent,
// which let light through walls into closed rooms.
// Leaves and interior nodes apart (nodeSample picks): a trilinear sum, whose 8 nodes share a level, runs one
// of them; llvmpipe would run both for every node where the choice is made per node (11 % of the trace).
// Leaf `node` (child word `word`) of opacity `a` along dir: its radiance as its facing shows it, premultiplied.
Sample leafSeen(uint node, uint word, float a, vec3 dir) {
    SVOGI_TALLY(kCountWords, a > 0.0 ? 1 : 0);
    return a > 0.0 ? Sample(a * leafFacing(word, dir) * unpackRgb9e5(nodeRadiance[node]), a) : Sample(vec3(0.0), 0.0);
}
Sample leafSample(uint node, vec3 dir) {
    if (node == kInvalidNode) return Sample(vec3(0.0), 0.0);
    SVOGI_TALLY(kCountWords, 1);
    uint word = nodeChild[node];
    return leafSeen(node, word, float(nodeOpacity(word)) / 255.0, dir);
}
// The entry-side test (SVOGI_ENTRY_SIDE). gBehind, set by the trilinear sum for the node it samples: how far
// the node reaches behind the cone's apex along each axis (world; <= 0 where it does not, and outside a
// cone's march). A face's value is what a ray entering through that face meets first; where the apex lies
// inside the node's extent along the axis and the face's near-layer bit says that this lies mostly in the
// entry half, it is likely behind the apex (from inside a room, a coarse node's view of a wall's sunlit outer
// face), and the axis is left out. gLeftOut: no axis with opacity was left, so the sum leaves out the node.
vec3 gBehind = vec3(-1.0);
bool gLeftOut = false;

// An interior node by its child tile (0: an empty slot, or no node), whose record holds its values.
Sample interiorSampleOfTile(uint tile, vec3 dir) {
    Sample s = Sample(vec3(0.0), 0.0);
    if (tile == 0u) return s;
    uint base = tile * kTileDataWords;
    SVOGI_TALLY(kCountWords, 1);
    uint opacityWord = tileData[base + kTileOpacityWord];
    vec3 o = vec3(unpackOpacity3(opacityWord)) / 255.0;
    uvec3 face = uvec3(0u, 2u, 4u) + uvec3(lessThan(dir, vec3(0.0)));
#if SVOGI_ENTRY_SIDE
    vec3 nearLayer = vec3((uvec3(opacityWord >> kNearLayerShift) >> face) & 1u);
    vec3 kept = 1.0 - vec3(greaterThan(gBehind, vec3(0.0))) * nearLayer;
    gLeftOut = o != vec3(0.0) && o * kept == vec3(0.0);
    o *= kept;
#endif
    // Per axis without a loop: loops count against llvmpipe's iteration budget (see descend). The three
    // faces are read whatever their weight: a weight of 0 adds 0, and on llvmpipe a load under a branch costs
    // more than one without it (the branch only masks lanes: 0.92x the trace time, docs/performance.md).
    vec3 wa = dir * dir * o;
    s.radiance += wa.x * unpackRgb9e5(tileData[base + face.x]);
    s.radiance += wa.y * unpackRgb9e5(tileData[base + face.y]);
    s.radiance += wa.z * unpackRgb9e5(tileData[base + face.z]);
    SVOGI_TALLY(kCountWords, 3);
    float weight = wa.x + wa.y + wa.z;
    if (weight <= 0.0) return Sample(vec3(0.0), 0.0);
    s.opacity = crossingOpacity(o, dir);
    s.radiance *= s.opacity / weight;  // premultiplied by the opacity along dir
    return s;
}
uint childTileOf(uint node) {
    if (node == kInvalidNode) return 0u;
    SVOGI_TALLY(kCountWords, 1);
    return childTile(nodeChild[node]);
}
Sample interiorSample(uint node, vec3 dir) { return interiorSampleOfTile(childTileOf(node), dir); }
Sample nodeSample(uint node, vec3 dir, uint level) {
    return level == octree.levels ? leafSample(node, dir) : interiorSample(node, dir);
}

// The 2x2x2 nodes of `level` around p for trilinear weights: the lowest one's coordinate, and p's place
// between their centres (0..1 per axis). Inside the cube, the nodes beyond its faces repeat the outermost
// ones: a wall lying on a face of the cube would otherwise fade into the empty outside, and a cone crossing
// it would let half its light go.
void trilinearCell(vec3 p, uint level, out ivec3 lowest, out vec3 f) {
    vec3 u = (p - octree.origin) / (octree.side / float(1u << level)) - 0.5;
    vec3 g = (p - octree.origin) / octree.side;
    if (all(greaterThanEqual(g, vec3(0.0))) && all(lessThan(g, vec3(1.0))))
        u = clamp(u, vec3(0.0), vec3(float(1u << level) - 1.0));
    vec3 base = floor(u);
    f = u - base;
    lowest = ivec3(base);
}
float trilinearWeight(vec3 f, ivec3 o) {
    vec3 w = mix(1.0 - f, f, vec3(o));
    return w.x * w.y * w.z;
}

// The receiver's plane while a cone marches (gClipBehind): a node that reaches behind it
// holds the receiver's own wall and whatever lies on the wall's far side, and its directional values show that
// far side first (a ray travelling down through a ceiling's node sees the sunlit roof above the ceiling before
// the ceiling itself). Such a node's trilinear weight is scaled by the share of its extent along the normal
// that lies in front of the plane, and the weights renormalized, so the sample is mostly what lies in front of
// the receiver. A share, not all or nothing: a node that straddles the plane also holds what stands on the
// surface (a floor panel, a strip 2 mm off its wall), which leaving the node out lost; and the weight falls
// smoothly to zero as the node passes behind the plane, where it dropped from whole to nothing as soon as the
// node reached behind it (docs/quality.md, "The clip by the share in front"). The entry-side test (gEntrySide,
// above) leaves out whole faces of any node that reaches behind the apex, not only those of the receiver's
// wall, and renormalizes likewise. Both are on by default (docs/quality.md has them apart and together).
vec3 gPlanePoint = vec3(0.0), gPlaneNormal = vec3(0.0);
bool gClipBehind = false, gEntrySide = false;  // gEntrySide: in a cone's march, with SVOGI_ENTRY_SIDE

// Trilinear over the 8 nodes of `level` around world position p. Each node is seen along the line from the
// cone's apex to its centre rather than along the cone's axis: a wide cone sees the floor below its axis from
// above, even where the axis runs parallel to the floor. SVOGI_TRILINEAR(NODE, SAMPLE, FACES) is the loop:
// NODE finds node i (at offset o from the lowest, b) before any node is skipped, SAMPLE reads it; FACES (a
// constant) says that the nodes are interior ones, whose faces the entry-side test reads.
#define SVOGI_TRILINEAR(NODE, SAMPLE, FACES)                                                               \
    float size = octree.side / float(1u << level);                                                         \
    vec3 f;                                                                                                \
    trilinearCell(p, level, b, f);                                                                         \
    Sample acc = Sample(vec3(0.0), 0.0);                                                                   \
    float used = 0.0;                                                                                      \
    /* How far a node reaches from its centre along the plane's normal (the clip's share in front). */    \
    float reach = 0.5 * size * (abs(gPlaneNormal.x) + abs(gPlaneNormal.y) + abs(gPlaneNormal.z));          \
    for (uint i = 0u; i < 8u; ++i) {                                                                       \
        ivec3 o = ivec3(octantOffset(i));                                                                  \
        uint node = NODE;                                                                                  \
        float w = trilinearWeight(f, o);                                                                   \
        if (w <= 0.0) continue;                                                                            \
        vec3 centre = octree.origin + (vec3(b + o) + 0.5) * size;                                          \
        if (gClipBehind) {                                                                                 \
            w *= clamp(0.5 + 0.5 * dot(centre - gPlanePoint, gPlaneNormal) / reach, 0.0, 1.0);            \
            if (w <= 0.0) continue;                                                                        \
        }                                                                                                  \
        vec3 seen = centre - apex;                                                                         \
        if (SVOGI_ENTRY_SIDE != 0 && FACES) gBehind = gEntrySide ? 0.5 * size - abs(seen) : vec3(-1.0);    \
        float len = length(seen);                                                                          \
        Sample s = SAMPLE(node, len > 0.0 ? seen / len : vec3(0.0, 0.0, 1.0));                             \
        if (SVOGI_ENTRY_SIDE != 0 && FACES) gBehind = vec3(-1.0);                                          \
        if (SVOGI_ENTRY_SIDE != 0 && FACES && gLeftOut) {                                                  \
            gLeftOut = false;                                                                              \
            continue;                                                                                      \
        }                                                                                                  \
        used += w;                                                                                         \
        acc.radiance += w * s.radiance;                                                                    \
        acc.opacity += w * s.opacity;                                                                      \
    }                                                                                                      \
    if ((gClipBehind || gEntrySide) && used > 0.0) {                                                       \
        acc.radiance /= used;                                                                              \
        acc.opacity /= used;                                                                               \
    }                                                                                                      \
    return acc;

// The node at b + o from the child tiles of the 8 nodes one level up around the same point (lowest at
// `up`): they hold every parent of these 8 (the finer cell's lowest corner, 2 u + 1/2 in the coarser cell's
// units, lies within half a node of the coarser cell's own), inside the cube's clamp too.
#define SVOGI_FROM_PARENTS                                                                                 \
    fromParent(parentTiles[parentIndex(b + o, up)], b + o)
uint parentIndex(ivec3 c, ivec3 up) {
    ivec3 d = clamp((c >> 1) - up, ivec3(0), ivec3(1));
    return uint(d.x + 2 * d.y + 4 * d.z);
}
uint fromParent(uint tile, ivec3 c) {
    return tile == 0u ? kInvalidNode : tile * 8u + octantOf(uvec3(c));
}

// Leaves, looked up.
Sample leafLevel(vec3 p, vec3 apex) {
    uint level = octree.levels;
    ivec3 b;
    SVOGI_TRILINEAR(lookupNode(b + o, level), leafSample, false)
}
// Interior nodes, looked up by their child tiles (0: none), which `tiles` keeps for the level below.
#define SVOGI_OWN_TILE(node, dir) interiorSampleOfTile(tiles[i], dir)  // node i's tile, kept by the look-up
Sample interiorLevel(vec3 p, uint level, vec3 apex, out ivec3 b, out uint tiles[8]) {
    SVOGI_TRILINEAR((tiles[i] = lookupTile(b + o, level)), SVOGI_OWN_TILE, true)
}
#undef SVOGI_OWN_TILE
// The level below an interior one, from its tiles.
Sample leafLevelBelow(vec3 p, vec3 apex, ivec3 up, uint parentTiles[8]) {
    uint level = octree.levels;
    ivec3 b;
    SVOGI_TRILINEAR(SVOGI_FROM_PARENTS, leafSample, false)
}
Sample interiorLevelBelow(vec3 p, uint level, vec3 apex, ivec3 up, uint parentTiles[8]) {
    ivec3 b;
    SVOGI_TRILINEAR(SVOGI_FROM_PARENTS, interiorSample, true)
}
#undef SVOGI_TRILINEAR
#undef SVOGI_FROM_PARENTS

// The level a sample reads without the blend: the nearest to `level` (continuous, 0 root .. L leaves).
uint nearestLevel(float level) { return uint(floor(clamp(level, 0.0, float(octree.levels)) + 0.5)); }

// Quadrilinear: `level` is continuous (0 root .. L leaves). The finer level's nodes come from the coarser's
// child tiles, not from look-ups. Each kind of level is a loop: llvmpipe runs what is written, and a loop no
// lane enters costs little. Without SVOGI_LEVEL_BLEND, trilinear at the nearest level.
Sample sampleOctree(vec3 p, float level, vec3 apex) {
    SVOGI_TALLY(kCountSamples, 1);
#if !SVOGI_LEVEL_BLEND
    uint nearest = nearestLevel(level);
    if (nearest >= octree.levels) return leafLevel(p, apex);
    ivec3 unusedUp;
    uint unusedTiles[8];
    return interiorLevel(p, nearest, apex, unusedUp, unusedTiles);
#else
    float l = clamp(level, 0.0, float(octree.levels));
    uint l0 = uint(floor(l));
    float t = l - float(l0);
    if (l0 >= octree.levels) return leafLevel(p, apex);
    ivec3 up;
    uint tiles[8];
    Sample a = interiorLevel(p, l0, apex, up, tiles);
    Sample b = l0 + 1u == octree.levels ? leafLevelBelow(p, apex, up, tiles)
                                        : interiorLevelBelow(p, l0 + 1u, apex, up, tiles);
    if (t <= 0.001) return a;
    return Sample(mix(a.radiance, b.radiance, t), mix(a.opacity, b.opacity, t));
#endif
}

// The cross-section's axes: e1 along the surface, e2 in the plane of the cone's axis and the normal.
void footprintBasis(vec3 dir, vec3 surfaceNormal, out vec3 e1, out vec3 e2) {
    vec3 side = cross(dir, surfaceNormal);
    e1 = normalize(dot(side, side) > 1e-4 ? side : cross(dir, abs(dir.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0)));
    e2 = cross(dir, e1);
}
// Tap k's corner of the cross-section: the signs of its offsets along e1 and e2.
vec2 footprintCorner(int k) { return vec2((k & 1) == 0 ? 1.0 : -1.0, k < 2 ? 1.0 : -1.0); }
// Four taps where the cone is wider than this (r = 0.35 of its diameter, in world units).
bool footprintIsWide(float r, bool wide) { return wide && r >= 2.0 * octree.side / float(octree.resolution); }

// The cone's footprint at one step: one quadrilinear sample, or (wide) four at the diagonals of the cone's
// cross-section, 0.35 of its diameter from the axis. A single sample of nodes half the cone's diameter sees
// a small bright object with up to twice its share near the axis and almost none near the rim; four spread
// samples are closer to the flat disc the cone covers.
// Cones narrower than about six voxels take one sample: spreading them there too moved the figures in
// docs/quality.md by at most 0.003 (at 128^3 and 256^3) and cost a fifth of the trace.
Sample footprintSample(vec3 centre, vec3 dir, vec3 surfaceNormal, float diameter, float level, vec3 apex,
                       bool wide) {
    float r = 0.35 * diameter;
    int taps = footprintIsWide(r, wide) ? 4 : 1;
    vec3 e1 = vec3(0.0), e2 = vec3(0.0);
    if (taps > 1) {
        footprintBasis(dir, surfaceNormal, e1, e2);
        r *= 0.70710678;  // the diagonals
    }
    Sample acc = Sample(vec3(0.0), 0.0);
    for (int k = 0; k < taps; ++k) {
        vec2 d = r * footprintCorner(k);
        Sample s = sampleOctree(centre + d.x * e1 + d.y * e2, level, apex);
        acc.radiance += s.radiance;
        acc.opacity += s.opacity;
    }
    return Sample(acc.radiance / float(taps), acc.opacity / float(taps));
}

// The leaf at c as seen along `dir` from surface point `sp` (normal `sn`), or nothing where it is one of the
// surface's own voxels: behind its plane, or just in front of it and facing the same way.
Sample nearFieldLeaf(ivec3 c, vec3 dir, vec3 sp, vec3 sn) {
    Sample none = Sample(vec3(0.0), 0.0);
    uint level = octree.levels;
    float size = octree.side / float(1u << level);
    float height = dot(octree.origin + (vec3(c) + 0.5) * size - sp, sn);
    if (height < -0.25 * size) return none;
    uint node = lookupNode(c, level);
    if (node == kInvalidNode) return none;
    SVOGI_TALLY(kCountWords, 1);
    uint word = nodeChild[node];
    if (height < size && leafAgreement(word) > 0.5 && dot(leafNormal(word), sn) > 0.7) return none;
    // Seen along the ray, not from sp: at this range the node's centre says little about where its surface
    // lies. As opaque as the ray crosses the leaf's surface (leafOpacityAlong), not wholly from every side: a
    // probe that grazes a surface passes it, as the mipmap's axis opacities let coarse nodes pass it
    // (docs/quality.md, "Leaves seen along the probe"). The march's trilinear leaf samples stay isotropic:
    // there it changed the suite by 0.003, cost 3 % more trace time and leaked more (measured).
    return leafSeen(node, word, leafOpacityAlong(word, dir), dir);
}
// Trilinear over the leaves around q.
Sample nearFieldSample(vec3 q, vec3 dir, vec3 sp, vec3 sn) {
    ivec3 b;
    vec3 f;
    trilinearCell(q, octree.levels, b, f);
    Sample acc = Sample(vec3(0.0), 0.0);
    for (uint i = 0u; i < 8u; ++i) {
        ivec3 o = ivec3(octantOffset(i));
        float w = trilinearWeight(f, o);
        if (w <= 0.0) continue;
        Sample s = nearFieldLeaf(b + o, dir, sp, sn);
        acc.radiance += w * s.radiance;
        acc.opacity += w * s.opacity;
    }
    return acc;
}

// The ray from the surface point itself, from `start` to `reach` along it, at leaf resolution. The cone
// proper starts off the surface (so that the surface does not occlude itself), which hides what lies right
// beside the surface point: the ceiling a few millimetres from an emitter's edge sees that edge fill half its
// hemisphere. Each sample counts as a whole crossing of its nodes: this only asks whether a surface is there.
// The samples are a quarter voxel apart through the first voxel and half a voxel apart after it (a quarter
// throughout met more surfaces than there are: docs/quality.md); trilinear within 1.5 voxels, and beyond them
// (tilted cones reach further: traceCone) the nearest leaf alone: trilinear there too cost a tenth more
// look-ups per traced pixel. The first sample is at `start` (a quarter voxel, or further for a probe whose
// first voxels another probe has covered). True when a surface is met, at distance tHit; `radiance` is what it
// shows.
bool nearFieldHit(vec3 sp, vec3 dir, vec3 sn, float start, float reach, out vec3 radiance, out float tHit) {
    float leaf = octree.side / float(octree.resolution);
    float transmit = 1.0;
    radiance = vec3(0.0);
    for (float t = start; t <= reach; t += (t < 0.75 * leaf ? 0.25 : 0.5) * leaf) {
        SVOGI_TALLY(kCountSteps, 1);
        vec3 q = sp + dir * t;
        Sample s = t < 1.5 * leaf ? nearFieldSample(q, dir, sp, sn)
                                  : nearFieldLeaf(ivec3(floor((q - octree.origin) / leaf)), dir, sp, sn);
        if (s.opacity <= 0.0) continue;
        radiance += transmit * s.radiance;  // premultiplied: opacity x radiance
        transmit *= 1.0 - s.opacity;
        if (transmit < 0.5) {
            radiance /= 1.0 - transmit;
            tHit = t;
            return true;
        }
    }
    return false;
}

struct ConeResult {
    vec3 radiance;
    float aoOcclusion;   // accumulated opacity within aoDistance
};

// Distance along the ray (origin, dir) to where it leaves the box [lo, lo + size]^3 that holds it. An axis the
// ray does not move along never ends it: with the division's 0 there, every ray along a wall's normal or in a
// wall's plane left every box at once, and the empty-space skips below did not skip.
float exitDistance(vec3 origin, vec3 dir, vec3 lo, float size) {
    vec3 invDir = 1.0 / max(abs(dir), vec3(1e-8)) * sign(dir);
    vec3 far = lo + step(vec3(0.0), dir) * size;
    vec3 t = mix(vec3(1e30), (far - origin) * invDir, notEqual(dir, vec3(0.0)));
    return min(t.x, min(t.y, t.z));
}

// Whether a ray at cell c, outside the n^3 grid of its level, stays outside while it goes on along dir: it lies
// beyond a face of the grid on an axis along which it does not move back.
bool neverEntersGrid(ivec3 c, int n, vec3 dir) {
    return any(bvec3(uvec3(lessThan(c, ivec3(0))) & uvec3(lessThanEqual(dir, vec3(0.0))))) ||
           any(bvec3(uvec3(greaterThanEqual(c, ivec3(n))) & uvec3(greaterThanEqual(dir, vec3(0.0)))));
}

// Distance along a ray to the first surface that stops it (its transmittance under `threshold`), marched
// through the nodes of `level` (nearest node per step); maxDist when it meets none. Empty space is skipped:
// when the descent ends in an empty node above `level`, the march jumps to its first step past that node's
// far side (the same steps as without skipping, minus the empty ones); outside the cube and moving away from
// it, nothing is left to meet.
// At most kAxisMaxSteps steps, then no wall: with the default cones a pixel marches 52 of these rays (13
// cones, 4 quadrants), and at 2048^3, where nothing is skipped, they could spend llvmpipe's loop budget
// (65,535 iterations an invocation, DEVELOPERS.md), which then ends every later loop. Up to 512^3 no ray
// takes that many (its steps lie half a node apart along at most the cube's diagonal, the march's default
// reach: sqrt(3) x the resolution's count, 887 at 512^3 and 4 % more for a quadrant's tilted ray, less every
// empty node skipped); at 1024^3 only one that crosses more than half the cube without skipping.
const int kAxisMaxSteps = 1024;
float firstHitDistance(vec3 origin, vec3 dir, float startDist, float maxDist, uint level, float threshold) {
    float size = octree.side / float(1u << level);
    float stride = 0.5 * size;
    float transmit = 1.0;
    int taken = 0;
    for (float k = 0.0; startDist + k * stride < maxDist && taken < kAxisMaxSteps; k += 1.0, ++taken) {
        float t = startDist + k * stride;
        SVOGI_TALLY(kCountSteps, 1);
        vec3 u = (origin + dir * t - octree.origin) / size;
        ivec3 c = ivec3(floor(u));
        int n = 1 << level;
        if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) {
            if (neverEntersGrid(c, n, dir)) return maxDist;
            continue;
        }
        // Descend; stop at the first empty slot.
        uvec3 q = uvec3(c);
        uint empty;
        uint node = descend(q, level, empty);
        if (node == kInvalidNode) {
            float esize = octree.side / float(1u << empty);
            float tExit = exitDistance(origin, dir, octree.origin + vec3(q >> (level - empty)) * esize, esize);
            k = max(k, ceil((tExit - startDist) / stride) - 1.0);
            continue;
        }
        transmit *= 1.0 - nodeSample(node, dir, level).opacity;
        if (transmit < threshold) return t;
    }
    return maxDist;
}
// The wall a cone's axis (or a quadrant's ray) meets: through the nodes one level above the leaves.
float axisHitDistance(vec3 origin, vec3 dir, float startDist, float maxDist, float wallTransmittance) {
    uint level = octree.levels > 0u ? octree.levels - 1u : 0u;
    return firstHitDistance(origin, dir, startDist, maxDist, level, wallTransmittance);
}

// How far the near-field probe reaches along a direction `cosTilt` off the normal: `base` along the normal,
// 1 / cos^2 of the tilt further (up to 4x). The cone's apex lies off the surface along the normal, so a tilted
// cone passes above what lies low beside the surface point (the wall right above a strip light, lit by the
// strip's top at grazing angles). At the ring's 52 degrees the probe reaches 3.5 voxels, 2.1 above the surface
// (the cone's first sample lies 2.6 above it: 1.5 offset, 0.6 along the axis, 0.5 pushed off).
float nearProbeReach(float base, float cosTilt) {
    float c = max(cosTilt, 0.5);
    return base / (c * c);
}
// The direction `extra` (radians) further off the normal than dir, in the plane of dir and the normal, and at
// most 85 degrees off it: the side of a tilted cone nearest the surface.
vec3 outerProbeDirection(vec3 dir, vec3 normal, float extra) {
    float c = dot(dir, normal);
    vec3 along = normalize(dir - normal * c);
    float tilt = min(acos(clamp(c, -1.0, 1.0)) + extra, 1.48);
    return normal * cos(tilt) + along * sin(tilt);
}

// What the last cone's march did, for a probing trace (SVOGI_PROBE, svogi render --probe): the near field's
// opacity, the distance to the wall its axis met (0: none), its steps and the opacity the wall fill added.
// gProbeAlpha: its opacity at the end.
// gProbeSteps: the cone being marched is the one whose steps the probe records (svogi render --probe-steps),
// into the record's `steps` (the trace declares `probe` before it includes this file).
#ifdef SVOGI_PROBE
vec4 gProbeMarch = vec4(0.0);
float gProbeAlpha = 0.0;
bool gProbeSteps = false;
#define SVOGI_PROBE_SET(component, value) gProbeMarch.component = (value)
#define SVOGI_PROBE_ALPHA(value) gProbeAlpha = (value)
#else
#define SVOGI_PROBE_SET(component, value)
#define SVOGI_PROBE_ALPHA(value)
#endif

// How a cone marches (the same for every cone of a pixel but the AO distance, 0 for the specular cone).
struct ConeMarch {
    float maxDistance;        // world
    float stepFactor;         // step as a fraction of the cone's diameter
    float startDistance;      // where the march starts along the axis, world
    float aoDistance;         // opacity gathered before it is the cone's AO, world
    bool stopAtWall;          // end the cone just past the first wall its axis meets
    float wallTransmittance;  // transmittance along the axis that counts as a wall
    float wallMargin;         // how far past the hit the cone still gathers, x the hit's distance
    bool wideFootprint;       // four samples across wide cones
    bool nearField;           // probe the first voxel from the surface point itself
    bool clipBehind;          // weigh nodes by their share in front of the receiver's plane (SVOGI_TRILINEAR)
    bool wallFill;            // a walled cone takes what its march left open from the wall it stopped at
};

// The near field of a cone: until it is 1.5 voxels wide, and no further than 1.5 voxels (narrow specular
// cones), along the normal; further as the cone tilts (nearProbeReach). A surface met within the untilted
// reach fills the whole cone (`whole`); one met further fills nearBase / tHit of it, and the march (or the
// rays) gathers the rest. Where the axis' probe meets nothing, a tilted cone probes once more along its side
// nearest the surface (a quarter of its aperture further off the normal), where the offset apex misses most:
// the wall a few voxels above a strip light sees the strip's top 68-90 degrees off its normal
// (docs/quality.md). Returns the opacity it gave the cone, `color` its light premultiplied by it.
float coneNearField(vec3 surface, vec3 dir, vec3 surfaceNormal, float aperture, out vec3 color, out bool whole) {
    float leaf = octree.side / float(octree.resolution);
    float nearBase = min(0.75 * leaf / tan(0.5 * aperture), 1.5 * leaf);
    vec3 near;
    float tHit;
    float alpha = 0.0;
    color = vec3(0.0);
    whole = false;
    float cosAxis = dot(dir, surfaceNormal);
    if (nearFieldHit(surface, dir, surfaceNormal, 0.25 * leaf, nearProbeReach(nearBase, cosAxis), near, tHit)) {
        if (tHit <= nearBase) {
            SVOGI_PROBE_SET(x, 1.0);
            SVOGI_PROBE_ALPHA(1.0);
            color = near;
            whole = true;
            return 1.0;
        }
        alpha = nearBase / tHit;
        color = alpha * near;
    } else if (cosAxis < 0.985) {
        vec3 side = outerProbeDirection(dir, surfaceNormal, 0.25 * aperture);
        if (nearFieldHit(surface, side, surfaceNormal, 1.75 * leaf, nearProbeReach(nearBase, dot(side, surfaceNormal)),
                         near, tHit)) {
            alpha = min(1.0, nearBase / tHit);
            color = alpha * near;
        }
    }
    SVOGI_PROBE_SET(x, alpha);
    SVOGI_PROBE_ALPHA(alpha);
    return alpha;
}

// March a cone front to back from `origin` (off the surface point `surface`). The level follows the cone's
// diameter; opacity is corrected for the step.
ConeResult traceCone(vec3 surface, vec3 origin, vec3 dir, vec3 surfaceNormal, float aperture, ConeMarch m) {
    float maxDist = m.maxDistance, stepFactor = m.stepFactor, startDist = m.startDistance, aoDist = m.aoDistance;
    float leaf = octree.side / float(octree.resolution);
    float L = float(octree.levels);
    float tanHalf = tan(0.5 * aperture);
    vec3 color = vec3(0.0);
    float alpha = 0.0, aoAlpha = 0.0;
    SVOGI_PROBE_SET(xyzw, vec4(0.0));
    if (m.nearField) {
        bool whole;
        alpha = coneNearField(surface, dir, surfaceNormal, aperture, color, whole);
        if (whole) return ConeResult(color, 1.0);
        // Nothing left for the march to gather (the same result as marching it).
        if (alpha >= 0.99) return ConeResult(color, startDist < aoDist ? alpha : 0.0);
    }
    float dist = startDist;
    gPlanePoint = surface;
    gPlaneNormal = surfaceNormal;
    // A cone sees nothing beyond the first wall its axis meets: coarse nodes past it would mix in what lies
    // on the wall's other side (the main source of light leaking into closed rooms). With the quadrant walls
    // (SVOGI_QUADRANT_WALLS) the cone is four sub-cones, the quarters of its cross-section that the wide
    // footprint's four taps sample: each has its own wall, met by a ray from the apex through its tap, and its
    // own front-to-back sum, and the cone's light is their mean. With one wall for the whole cone, a block
    // that its axis meets hid everything behind it and a block beside the axis hid almost nothing, so each
    // cone drew the block's outline sharply on the walls around it (twelve offset copies of a blurred shadow:
    // docs/quality.md, "The quadrant walls"). Without them, one sub-cone along the axis whose sample is the
    // footprint's mean.
    const int kQuadrants = SVOGI_QUADRANT_WALLS != 0 ? 4 : 1;
    vec3 e1, e2;
    footprintBasis(dir, surfaceNormal, e1, e2);
    // A tap's offset along e1 and e2 per unit of distance (footprintSample: 0.35 of the diameter, diagonal).
    float spread = kQuadrants > 1 ? 0.35 * 0.70710678 * 2.0 * tanHalf : 0.0;
    // The quadrants' state, one component each (those the cone has: `quadrants`; the rest stay 0).
    vec4 quadrants = kQuadrants > 1 ? vec4(1.0) : vec4(1.0, 0.0, 0.0, 0.0);
    vec4 wallAt = vec4(maxDist);  // distance to each quadrant's wall (maxDist: none)
    vec4 endAt = vec4(maxDist);   // where each quadrant's march ends
    vec4 quadAlpha = quadrants * alpha, quadAo = vec4(0.0), quadFill = vec4(0.0);
    vec4 quadR = quadrants * color.r, quadG = quadrants * color.g, quadB = quadrants * color.b;
    bool walledAny = false;
    if (m.stopAtWall) {
        for (int q = 0; q < kQuadrants; ++q) {
            vec3 v = dir + spread * (footprintCorner(q).x * e1 + footprintCorner(q).y * e2);
            float scale = kQuadrants > 1 ? length(v) : 1.0;  // the ray's distance per unit of the cone's
            float hit = axisHitDistance(origin, v / scale, startDist * scale, maxDist * scale, m.wallTransmittance) / scale;
            if (hit < maxDist) {
                walledAny = true;
                wallAt[q] = hit;
                endAt[q] = min(maxDist, hit * m.wallMargin + leaf);
            }
        }
    }
    SVOGI_PROBE_SET(y, walledAny ? min(min(wallAt.x, wallAt.y), min(wallAt.z, wallAt.w)) : 0.0);
    float marchEnd = max(max(endAt.x, endAt.y), max(endAt.z, endAt.w));
    vec4 reached = vec4(dist);  // how far each quadrant marched: the first step it no longer took
    gClipBehind = m.clipBehind;
    gEntrySide = SVOGI_ENTRY_SIDE != 0;
    for (int i = 0; i < 256 && dist < marchEnd; ++i) {
        // Still gathering: before its end and not yet opaque.
        vec4 open = quadrants * vec4(lessThan(vec4(dist), endAt)) * vec4(lessThan(quadAlpha, vec4(0.99)));
        if (open == vec4(0.0)) break;
        float diameter = max(leaf, 2.0 * tanHalf * dist);
        // Nodes of the cone's radius rather than its diameter: the trilinear footprint (one node each way)
        // then stays clear of the surface the cone left, which would otherwise occlude it at coarse levels.
        float nodeSize = max(leaf, 0.5 * diameter);
        float level = L - log2(nodeSize / leaf);
        // Pushed off the surface by the node size too, so coarse samples do not straddle it.
        vec3 centre = origin + dir * dist + surfaceNormal * (0.5 * nodeSize);
        float step = max(diameter * stepFactor, 0.5 * leaf);
        SVOGI_TALLY(kCountSteps, 1);
        // Opacity is that of a node of size nodeSize (without the blend, of the nearest level's node size); a
        // step crosses step/nodeSize of it.
#if !SVOGI_LEVEL_BLEND
        nodeSize = leaf * exp2(L - float(nearestLevel(level)));
#endif
#if SVOGI_QUADRANT_WALLS
        // Each quadrant its own tap where the footprint is wide; one sample for all of them where it is not.
        float r = 0.35 * diameter;
        bool four = footprintIsWide(r, m.wideFootprint);
        r *= 0.70710678;
        int taps = four ? 4 : 1;
        for (int k = 0; k < taps; ++k) {
            vec4 adds = four ? open * vec4(equal(ivec4(0, 1, 2, 3), ivec4(k))) : open;
            if (adds == vec4(0.0)) continue;
            vec2 d = four ? r * footprintCorner(k) : vec2(0.0);
            Sample s = sampleOctree(centre + d.x * e1 + d.y * e2, level, origin);
#else
        {
            vec4 adds = open;
            Sample s = footprintSample(centre, dir, surfaceNormal, diameter, level, origin, m.wideFootprint);
#endif
            float a = 1.0 - pow(max(1.0 - s.opacity, 0.0), step / nodeSize);
            vec3 c = s.opacity > 0.0 ? s.radiance / s.opacity : vec3(0.0);
            vec4 w = adds * (1.0 - quadAlpha) * a;
            quadR += w * c.r;
            quadG += w * c.g;
            quadB += w * c.b;
            quadAlpha += w;
        }
        if (dist < aoDist) quadAo = quadAlpha;
#ifdef SVOGI_PROBE
        if (gProbeSteps && i < int(kProbeSteps))
            probe.steps[i] = ProbeStep(vec4(dist, level, diameter, dot(open, vec4(1.0, 2.0, 4.0, 8.0))), quadAlpha,
                                       (quadR + quadG + quadB) / 3.0);
#endif
        dist += step;
        reached = mix(reached, vec4(dist), open);
        SVOGI_PROBE_SET(z, float(i + 1));
    }
    gClipBehind = gEntrySide = false;
    for (int q = 0; q < kQuadrants; ++q) {
        float hit = wallAt[q];
        bool walled = hit < maxDist;
        vec3 v = dir + spread * (footprintCorner(q).x * e1 + footprintCorner(q).y * e2);
        vec3 added = vec3(0.0);
        if (walled && 2.0 * tanHalf * hit <= 2.0 * leaf && quadAlpha[q] < 0.99) {
            // A wall met while the cone is still no wider than two voxels ends it: the nodes around the hit
            // are what the whole cone sees. The march, which starts off the surface, misses such walls (a
            // ceiling right beside an emitter's edge).
            Sample s = sampleOctree(origin + v * hit, L, origin);
            if (s.opacity > 0.0) added = (1.0 - quadAlpha[q]) * s.radiance / s.opacity;
            quadAlpha[q] = 1.0;
        } else if (walled && m.wallFill && quadAlpha[q] < 0.99) {
            // A wider cone stopped at a wall sees the wall in what its march left open: the march
            // under-occludes a wall one node thick (its trilinear ramp composites to 0.75-1.0 of it), and what
            // lies there is the wall, not darkness (the sunlit rooms' deficit, docs/quality.md, "The wall
            // fill"). The wall as the octree shows it at the cone's width, half a node past the quadrant's hit,
            // with the clip and the entry-side test; only the opacity the march has not gathered yet, in the
            // wall's colour, so that a small bright panel the march has already seen is not counted again.
            float nodeSize = max(leaf, tanHalf * hit);
            gClipBehind = m.clipBehind;
            gEntrySide = SVOGI_ENTRY_SIDE != 0;
            Sample s = sampleOctree(origin + v * (hit + 0.5 * nodeSize), L - log2(nodeSize / leaf), origin);
            gClipBehind = gEntrySide = false;
            if (s.opacity > quadAlpha[q]) {
                added = (s.opacity - quadAlpha[q]) * s.radiance / s.opacity;
                quadFill[q] = s.opacity - quadAlpha[q];
                quadAlpha[q] = s.opacity;
            }
        }
        quadR[q] += added.r;
        quadG[q] += added.g;
        quadB[q] += added.b;
        if (reached[q] < aoDist) quadAo[q] = quadAlpha[q];  // stopped early: fully occluded
    }
#ifdef SVOGI_PROBE
    if (gProbeSteps) {
        probe.quadrantWalls = mix(vec4(0.0), wallAt, lessThan(wallAt, vec4(maxDist)));
        probe.quadrantFill = quadFill;
        probe.stepHeader.z = uint(kQuadrants);
    }
#endif
    // The mean of the quadrants.
    float share = 1.0 / float(kQuadrants);
    color = share * vec3(dot(quadR, vec4(1.0)), dot(quadG, vec4(1.0)), dot(quadB, vec4(1.0)));
    alpha = share * dot(quadAlpha, vec4(1.0));
    aoAlpha = share * dot(quadAo, vec4(1.0));
    SVOGI_PROBE_SET(w, share * dot(quadFill, vec4(1.0)));
    SVOGI_PROBE_ALPHA(alpha);
    return ConeResult(color, aoAlpha);
}

// Diffuse cones cast as rays (GiSettings::coneRays, SVOGI_CONE_RAYS > 0; 0: each cone marched as above). A
// cone's light is the mean of SVOGI_CONE_RAYS rays spread evenly over its solid angle (a spiral: equal steps
// of cos(theta) and the golden angle in phi). Each ray ends at the first leaf it meets (it starts off the
// surface, as the cones do, and does not meet its own). What it meets is read from the octree at the level
// of the ray's share of the cone's cross-section (nodes of 1 / sqrt(rays) of the cone's diameter there), so
// that the rays' light is filtered, not point-sampled. The march's sample reaches two to five cone widths
// across and composites what lies at other depths within it (the bright patch beside the dark wall a cone
// stops at), which the rays' own visibility does not: docs/quality.md, "The cones as rays". The near field
// is the march's. A ray that meets nothing within the cone's reach adds nothing; AO is the share of rays
// that meet something within the AO distance.
#ifndef SVOGI_CONE_RAYS
#define SVOGI_CONE_RAYS 0
#endif
#if SVOGI_CONE_RAYS > 0
ConeResult traceConeRays(vec3 surface, vec3 origin, vec3 dir, vec3 surfaceNormal, float aperture, ConeMarch m) {
    vec3 color = vec3(0.0);
    float alpha = 0.0;
    SVOGI_PROBE_SET(xyzw, vec4(0.0));
    if (m.nearField) {
        bool whole;
        alpha = coneNearField(surface, dir, surfaceNormal, aperture, color, whole);
        if (whole) return ConeResult(color, 1.0);
        if (alpha >= 0.99) return ConeResult(color, m.startDistance < m.aoDistance ? alpha : 0.0);
    }
    const int kRays = SVOGI_CONE_RAYS;
    float leaf = octree.side / float(octree.resolution);
    float cosHalf = cos(0.5 * aperture);
    // A ray's node size per unit of distance: the cone's diameter over sqrt(rays).
    float share = 2.0 * tan(0.5 * aperture) / sqrt(float(kRays));
    vec3 e1, e2;
    footprintBasis(dir, surfaceNormal, e1, e2);
    gPlanePoint = surface;
    gPlaneNormal = surfaceNormal;
    vec3 light = vec3(0.0);
    float met = 0.0, ended = 0.0;  // rays that met a surface within the AO distance, and at all
    for (int k = 0; k < kRays; ++k) {
        float ct = 1.0 - (float(k) + 0.5) / float(kRays) * (1.0 - cosHalf);
        float st = sqrt(max(0.0, 1.0 - ct * ct));
        float phi = 2.39996323 * float(k);
        vec3 r = normalize(ct * dir + st * (cos(phi) * e1 + sin(phi) * e2));
        float hit = firstHitDistance(origin, r, m.startDistance, m.maxDistance, octree.levels, 0.5);
        if (hit >= m.maxDistance) continue;
        ended += 1.0;
        if (hit < m.aoDistance) met += 1.0;
        float nodeSize = max(leaf, share * hit);
        gClipBehind = true;
        Sample s = sampleOctree(origin + r * hit, float(octree.levels) - log2(nodeSize / leaf), origin);
        gClipBehind = false;
        if (s.opacity > 0.0) light += s.radiance / s.opacity;
    }
    float open = 1.0 - alpha;
    SVOGI_PROBE_ALPHA(alpha + open * ended / float(kRays));  // the probe's opacity: the share that met a surface
    return ConeResult(color + open * light / float(kRays), alpha + open * met / float(kRays));
}
#endif

// Fraction of light that passes from `from` to `to` through the voxels of `level` (nearest node per step).
// Empty nodes are passed without a look-up: the steps inside them are only counted on (the same sum of
// steps as the plain march, so the same sample points and the same result), and a ray outside the cube and
// moving away from it meets nothing more. A point light's shadow rays, one per leaf, spent most of the
// injection descending into empty space (Sponza with the demo's light: docs/performance.md).
float voxelVisibility(vec3 from, vec3 to, uint level) {
    float size = octree.side / float(1u << level);
    vec3 d = to - from;
    float len = length(d);
    if (len <= 0.0) return 1.0;
    d /= len;
    float transmit = 1.0;
    int n = 1 << level;
    for (float t = 0.0; t < len && transmit > 0.01; t += size) {
        ivec3 c = ivec3(floor((from + d * t - octree.origin) / size));
        if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) {
            if (neverEntersGrid(c, n, d)) break;
            continue;
        }
        uint reached;
        uint node = descend(uvec3(c), level, reached);
        if (node == kInvalidNode) {
            float esize = octree.side / float(1u << reached);
            float exit = exitDistance(from, d, octree.origin + vec3(uvec3(c) >> (level - reached)) * esize, esize);
            // Short of the exit by a hair, so that a step that rounds into the next node is still taken;
            // the loop's own step then lands past it.
            while (t + size < exit - 1e-3 * size && t + size < len) t += size;
            continue;
        }
        transmit *= 1.0 - nodeSample(node, d, level).opacity;
    }
    return transmit;
}
