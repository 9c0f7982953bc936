package ua.lab4.gles.cli

import java.io.ByteArrayOutputStream
import java.io.PrintStream
import java.io.PrintWriter
import java.io.StringWriter
import kotlin.system.exitProcess
import picocli.CommandLine

/**
 * The tools' one command-line convention (the desktop tools and the app's phone-screen program), on picocli:
 * `--help` (or `-h`, [HelpOption]) prints the usage to stdout and exits 0; a bad argument (unknown option, missing
 * or malformed value, a value out of range) prints ONE line to stderr and exits 2 ([BAD_ARGUMENT]); otherwise the
 * tool runs. A tool is a picocli `@Command` class that is a [Tool]: picocli fills its `@Option` fields, [Tool.check]
 * rejects what picocli cannot (ranges, combinations) with an IllegalArgumentException whose message is that one
 * line, [Tool.run] does the work. The usage is [USAGE_WIDTH] columns and lists the options as the tool declares them.
 */
object Cli {
    /** The exit code of a bad argument. */
    const val BAD_ARGUMENT = 2

    /** Usage lines are wrapped at this width, the same on every terminal (the committed help files rely on it). */
    const val USAGE_WIDTH = 118

    /**
     * [paragraph] as description lines for a usage built in code (words greedily filled to [width] columns, the
     * width the hand-written descriptions keep, inside picocli's [USAGE_WIDTH]), e.g. one that lists declarations.
     */
    fun wrap(paragraph: String, width: Int = DESCRIPTION_WIDTH): List<String> {
        val lines = ArrayList<String>()
        for (word in paragraph.split(' ').filter { it.isNotEmpty() }) {
            val last = lines.lastOrNull()
            val fits = last != null && last.length + 1 + word.length <= width
            if (fits) lines[lines.lastIndex] = "$last $word" else lines.add(word)
        }
        return lines
    }

    /** The width of a description's lines ([wrap]). */
    const val DESCRIPTION_WIDTH = 108

    /** A command-line program: picocli-annotated options, then [check], then [run]. */
    interface Tool {
        /** Throws IllegalArgumentException with one readable line when the options do not fit together. */
        fun check() {}

        /** Does the work, once the options are parsed and checked. */
        fun run()
    }

    /** `main` of a tool: parses [args] into [tool] and runs it, or exits as the convention says. */
    fun main(tool: Tool, args: Array<String>) {
        val code = parse(tool, args, System.out, System.err) ?: return tool.run()
        System.out.flush()
        exitProcess(code)
    }

    /**
     * Parses [args] into [tool] and checks them: null when the tool should run; otherwise the exit code, after the
     * usage went to [out] (`--help`, 0) or one line to [err] (a bad argument, [BAD_ARGUMENT]).
     */
    fun parse(tool: Tool, args: Array<String>, out: PrintStream, err: PrintStream): Int? {
        val line = commandLine(tool)
        return try {
            val parsed = line.parseArgs(*args)
            if (parsed.isUsageHelpRequested) {
                out.print(usage(tool))
                0
            } else {
                tool.check()
                null
            }
        } catch (e: CommandLine.ParameterException) {
            err.println(oneLine(e.message))
            BAD_ARGUMENT
        } catch (e: IllegalArgumentException) {
            err.println(oneLine(e.message))
            BAD_ARGUMENT
        }
    }

    /** What [parse] did with a command line: its exit code (null: the tool would run) and what it printed. */
    class Parsed(val exitCode: Int?, val stdout: String, val stderr: String)

    /** [parse] with what it prints captured rather than printed, as the tool's `main` would see it (tests use it). */
    fun parseCaptured(tool: Tool, vararg args: String): Parsed {
        val out = ByteArrayOutputStream()
        val err = ByteArrayOutputStream()
        val code = parse(tool, arrayOf(*args), PrintStream(out, true, UTF8), PrintStream(err, true, UTF8))
        return Parsed(code, out.toString(UTF8), err.toString(UTF8))
    }

    private const val UTF8 = "UTF-8"

    /** [tool]'s usage text, as `--help` prints it (no colours, [USAGE_WIDTH] columns). */
    fun usage(tool: Tool): String {
        val text = StringWriter()
        commandLine(tool).usage(PrintWriter(text), CommandLine.Help.Ansi.OFF)
        return text.toString()
    }

    private fun commandLine(tool: Tool) = CommandLine(tool).apply {
        usageHelpWidth = USAGE_WIDTH
        commandSpec.usageMessage().sortOptions(false) // the usage lists the options as the tool declares them
        isCaseInsensitiveEnumValuesAllowed = true
        registerConverter(Size::class.java, converter(Size::parse))
        registerConverter(Pixel::class.java, converter(Pixel::parse))
        registerConverter(Rgb::class.java, converter(Rgb::parse))
        registerConverter(Xyz::class.java, converter(Xyz::parse))
    }

    /** [parse] for picocli: its IllegalArgumentException becomes picocli's "Invalid value for option ...: why". */
    private fun <T> converter(parse: (String) -> T) = CommandLine.ITypeConverter { text ->
        try {
            parse(text)
        } catch (e: IllegalArgumentException) {
            throw CommandLine.TypeConversionException(e.message)
        }
    }

    /** [message] on one line (picocli's may span two). */
    private fun oneLine(message: String?): String =
        (message ?: "bad argument").lines().map { it.trim() }.filter { it.isNotEmpty() }.joinToString(" ")
}
