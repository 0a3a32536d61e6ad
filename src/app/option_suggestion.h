// "did you mean --spp?" for a misspelt option: the known names nearest to what was typed by
// edit distance (letters swapped, missing, extra or wrong), and the names whose words it
// nearly matches ("--sample" is a word of --shadow-samples and of --spp's JSON key
// aa_samples). Nothing when no name is close: a wrong guess is worse than none.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fastrt {

// One name an option may be recognised by, and the flag shown for it: "spp" -> "--spp", and
// the JSON key "aa-samples" -> "--spp" too.
struct KnownOptionName {
    std::string name;  // without leading dashes; '_' written as '-'
    std::string flag;  // as the suggestion shows it
};

// Edit distance with adjacent transpositions (the optimal string alignment distance).
std::size_t option_edit_distance(std::string_view a, std::string_view b);

// The flags to suggest for `typed` (as given, with its dashes and any "=value"), nearest
// first, at most 4 and each once; empty when none is close enough.
std::vector<std::string> suggest_options(std::string_view typed,
                                         const std::vector<KnownOptionName>& known);

// "did you mean --spp?", "did you mean --spp or --shadow-samples?"; empty for no suggestion.
std::string suggestion_text(const std::vector<std::string>& flags);

}  // namespace fastrt
