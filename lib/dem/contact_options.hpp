// The contact model's options, one row each: command-line name, ContactOptions member, default,
// help, parser, the /parameters key and describe()'s key. deposit and collide declare their
// contact options from this table (cli/contact_options.hpp), deposit::Parameters records and
// reads them through it, and describe() prints it. Adding a slot variant touches its slot header,
// its registry row (contact_registry.cpp) and, for a new option, one row here.
#pragma once
#include <string>
#include <vector>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// The tools that offer the contact options; a default that differs between them is stated in
/// the option's row (ContactOptionRow::deposit_default) and in both tools' --help.
enum class ContactTool { collide, deposit };

/// The defaults of a tool: ContactOptions' for collide (the seed's model), with the rows'
/// deposit_default for deposit.
ContactOptions contact_defaults(ContactTool tool);

struct ContactOptionRow {
    enum class Kind {
        slot,    ///< a sub-model keyword (normal, damping, ...): its registry lists the choices
        choice,  ///< an enumerated variant (rupture, lever arm, ...)
        number,  ///< a double
        derived, ///< a double, NaN ("auto" in records) meaning derived from the others
        flag,    ///< a bool ("true"/"false" in records)
    };
    const char* option;        ///< command-line name without the leading "--"
    const char* record_key;    ///< attribute of /parameters (deposit)
    const char* describe_key;  ///< key in describe()
    Kind kind;
    const char* help;          ///< what it is (choices and default are appended by help_text)
    const char* default_text;  ///< the default as help shows it ("" : formatted from the value)
    double ContactOptions::*number = nullptr;  ///< Kind number / derived
    bool ContactOptions::*flag = nullptr;      ///< Kind flag
    std::string ContactOptions::*keyword = nullptr;  ///< Kind slot
    /// Kind choice: the member as text, and text to member (usage error on an unknown word).
    std::string (*choice_text)(const ContactOptions&) = nullptr;
    void (*choice_parse)(ContactOptions&, const std::string&) = nullptr;
    const char* choices = "";  ///< Kind choice: the words, with what they mean; Kind slot: a note on them
    /// deposit's default when it differs from collide's (NaN: the same), and why.
    double deposit_default = std::numeric_limits<double>::quiet_NaN();
    const char* deposit_reason = "";

    /// The option's value as text: keywords as they are, numbers to 17 digits, NaN "auto".
    std::string text(const ContactOptions& o) const;
    /// Sets the option from text as text() writes it (usage error naming the option otherwise).
    void parse(ContactOptions& o, const std::string& value) const;
    /// The --help line for `tool`: help, choices (slots: from the registry), default(s).
    std::string help_text(ContactTool tool) const;
};

/// Every contact option, in describe()'s order.
const std::vector<ContactOptionRow>& contact_option_table();

}  // namespace sizetopo::dem
