package ua.lab4.gles.cli

import picocli.CommandLine.Option

/**
 * `-h`, `--help` ("this text"), the same in every tool: a tool declares `@Mixin var help = HelpOption()` after its
 * own options, so the usage lists it last; [Cli.parse] then prints the usage on stdout and answers 0.
 */
class HelpOption {
    @Option(names = ["-h", "--help"], usageHelp = true, description = ["this text"])
    var requested: Boolean = false
}
