// The build's top levels from cells (OctreeBuilder::subdivideTopLevels): the batch's fragments mark the cells
// of level octree.cellLevel that they occupy; the list of those cells goes down the top levels in the
// fragments' place (a node there is flagged exactly when a cell below it is occupied), so that those levels'
// tags walk thousands of cells instead of millions of fragments, cellLevel's own too; then the fragments' tag of
// level cellLevel + 1 takes each fragment's node at cellLevel - 1 from a map written by the cells and steps
// down from there.
uint cellShift() { return octree.levels - octree.cellLevel; }
// Index of a cell of level `level` (position in that level's cells) in a dense grid of that level.
uint cellIndex(uvec3 cell, uint level) { return cell.x | (cell.y << level) | (cell.z << (2u * level)); }
