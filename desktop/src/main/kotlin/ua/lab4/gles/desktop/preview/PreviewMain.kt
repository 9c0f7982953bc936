@file:JvmName("PreviewMain")

package ua.lab4.gles.desktop.preview

import ua.lab4.gles.cli.Cli

/** `./lab4 preview`: [PreviewCommand]'s options, then [runPreview]. */
fun main(args: Array<String>) = Cli.main(PreviewCommand(), args)
