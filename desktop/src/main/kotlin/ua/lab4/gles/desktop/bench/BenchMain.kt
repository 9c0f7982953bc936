@file:JvmName("BenchMain")

package ua.lab4.gles.desktop.bench

import ua.lab4.gles.cli.Cli

/** `./lab4 bench`: [BenchCommand]'s options into a [BenchRequest] for [runBench]. */
fun main(args: Array<String>) = Cli.main(BenchCommand(), args)
