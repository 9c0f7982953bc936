package ua.lab4.gles.desktop.shots

import picocli.CommandLine.Command
import picocli.CommandLine.Model.CommandSpec
import picocli.CommandLine.Model.ISetter
import picocli.CommandLine.Model.OptionSpec
import picocli.CommandLine.Spec
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.ShaderOption

/**
 * `./lab4 shots`' flags of the engine's [ModelOption]s (a picocli mixin of [ShotsCommand]), built from the
 * declarations through picocli's programmatic API: one `--<id>=<words>` flag per option in [ModelOption.SHOWN]'s
 * order, with the option's [ModelOption.help], added where the mixin stands among the command's options. An
 * option not given draws each mode's own value; the words are the declaration's ([ModelOption.parse], any case).
 */
@Command
class ModelOptions {
    /** The word given for each option, by its id; absent: not given. */
    private val given = LinkedHashMap<String, String>()

    /** picocli hands over the command this mixin is in (the "mixee"): each option's flag is added to it. */
    @Spec(Spec.Target.MIXEE)
    fun addTo(command: CommandSpec) {
        for (o in ModelOption.SHOWN) command.addOption(flag(o))
    }

    private fun flag(o: ModelOption<*>): OptionSpec = OptionSpec.builder(o.flag)
        .paramLabel(o.paramLabel)
        .description(o.help)
        .type(String::class.java)
        .setter(
            object : ISetter {
                // picocli also sets each option's initial value, null (not given), e.g. before it reports an error.
                override fun <T : Any?> set(value: T): T? {
                    if (value == null) given.remove(o.id) else given[o.id] = value as String
                    return null
                }
            }
        )
        .build()

    /** The value of each option given, in [ModelOption.ALL]'s order; a word an option does not know: one line. */
    fun values(): List<ShaderOption> = ModelOption.ALL.mapNotNull { o -> given[o.id]?.let { o.parse(it) } }
}
