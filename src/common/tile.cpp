#include "common/tile.h"

#include <algorithm>

namespace fastrt {

std::vector<Tile> make_row_tiles(int width, int height, int rows) {
    std::vector<Tile> tiles;
    const int band = std::max(1, rows);
    for (int y = 0; y < height; y += band) {
        tiles.push_back(Tile{0, y, width, std::min(band, height - y)});
    }
    return tiles;
}

}  // namespace fastrt
