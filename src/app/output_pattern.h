// An output name for the frames of a movie: "frame-%04d.png" names frame 7 "frame-0007.png".
#pragma once

#include <string>

namespace fastrt {

class OutputPattern {
  public:
    // `text` may hold one printf-style conversion, "%d", "%Nd" or "%0Nd" (N: a width of 1 to
    // 9 digits), replaced by the frame number; "%%" is a literal '%'. Any other '%', or a second
    // conversion, throws std::invalid_argument("<option>: ...").
    OutputPattern(const std::string& text, const std::string& option);

    bool has_conversion() const { return has_conversion_; }

    // The name of frame `number` (the text itself, with "%%" made '%', when there is no
    // conversion).
    std::string name(int number) const;

  private:
    std::string before_;
    std::string after_;
    bool has_conversion_ = false;
    bool zero_pad_ = false;
    int width_ = 0;
};

}  // namespace fastrt
